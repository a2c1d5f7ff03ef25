// Round trip of one RehaStim 1 update: Rehastim1Stimulator::send() from the call to its return with the
// acknowledgement, against the fake device of tests/devices/sciencemode1 on a pseudo-terminal, paced at
// the 25 Hz tick (or back to back with --period-ms 0). It measures the software path (the handoff to
// the I/O thread, QSerialPort, the pty, the peer's reply), not the USB link: a real FTDI adapter adds
// its latency timer (1 ms when set) and the device its 2 ms (docs/SCIENCEMODE.md 5.6).
//
//   bench_sm1_roundtrip [--updates N=500] [--period-ms T=40] [--timeout-ms A=20]
#include "devices/sciencemode1/rehastim1_stimulator.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace reachstim;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int updates = 500;
  int period_ms = 40;
  int timeout_ms = sciencemode1::kDefaultAckTimeout_ms;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (flag == "--updates") {
      updates = value;
    } else if (flag == "--period-ms") {
      period_ms = value;
    } else if (flag == "--timeout-ms") {
      timeout_ms = value;
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (updates <= 0 || period_ms < 0 || timeout_ms <= 0) {
    std::fprintf(stderr, "--updates and --timeout-ms must be positive, --period-ms not negative\n");
    return 2;
  }

  sciencemode1::testing::FakeRehastim1 peer;
  if (!peer.ok()) {
    std::fprintf(stderr, "no pseudo-terminal\n");
    return 1;
  }
  sciencemode1::Rehastim1Options options;
  options.port = peer.path();
  options.ack_timeout_ms = timeout_ms;
  auto opened = sciencemode1::Rehastim1Stimulator::open(options);
  if (!opened) {
    std::fprintf(stderr, "%s\n", opened.error().c_str());
    return 1;
  }
  auto& stim = *opened.value();

  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(updates));
  int failed = 0;
  auto next = Clock::now();
  for (int i = 0; i < updates; ++i) {
    const double q = 10.0 + 10.0 * (i % 20) / 20.0;  // varying charges, so every update differs
    const auto t0 = Clock::now();
    const bool ok = stim.send({q, q / 2, 0.0, q / 4});
    const auto t1 = Clock::now();
    failed += ok ? 0 : 1;
    rtt_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    next += std::chrono::milliseconds(period_ms);
    std::this_thread::sleep_until(next);
  }
  std::sort(rtt_us.begin(), rtt_us.end());
  const auto at = [&](double p) { return rtt_us[static_cast<std::size_t>(p * (rtt_us.size() - 1))]; };
  const auto c = stim.counts();
  std::printf("bench_sm1_roundtrip: %d updates, period %d ms, timeout %d ms\n", updates, period_ms,
              timeout_ms);
  std::printf("  round trip p50 %.0f us, p99 %.0f us, max %.0f us\n", at(0.5), at(0.99), rtt_us.back());
  std::printf("  not acknowledged: %d; counts: sent %llu acked %llu nacked %llu missing %llu stray %llu\n",
              failed, static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.acked),
              static_cast<unsigned long long>(c.nacked), static_cast<unsigned long long>(c.missing),
              static_cast<unsigned long long>(c.stray));
  return 0;
}
