// The RehaStim 2 backend's two latencies against the fake device of tests/devices/sciencemode2 on a
// pseudo-terminal, at the 25 Hz tick: the acknowledgement round trip of an update (send() to the I/O
// thread counting the positive acknowledgement), and a stop request (stopAll() from this thread, at a
// random phase of the tick) to the fake device having read the whole StopChannelListMode frame. It
// measures the software path (handoff, I/O thread wake-up, QSerialPort, the pty, the peer), not the USB
// link: a real FTDI adapter adds its latency timer and the device its 10-24 ms (docs/SCIENCEMODE.md 6.5).
//
//   bench_sm2_roundtrip [--updates N=500] [--stops M=1000]
#include "devices/sciencemode2/rehastim2_stimulator.h"
#include "tests/devices/sciencemode2/fake_rehastim2.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace reachstim;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint8_t kStop = 34;
constexpr auto kTick = std::chrono::milliseconds(40);

void report(const char* what, std::vector<double> ms) {
  if (ms.empty()) {
    std::printf("%s: no samples\n", what);
    return;
  }
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))];
  };
  std::printf("%s: n %zu, p50 %.3f ms, p99 %.3f ms, max %.3f ms\n", what, ms.size(), at(0.5), at(0.99),
              ms.back());
}

double since_ms(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int updates = 500;
  int stops = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (flag == "--updates") {
      updates = value;
    } else if (flag == "--stops") {
      stops = value;
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (updates <= 0 || stops <= 0) {
    std::fprintf(stderr, "--updates and --stops must be positive\n");
    return 2;
  }
  sciencemode2::testing::FakeRehastim2 peer(std::chrono::milliseconds(40));
  if (!peer.ok()) {
    std::fprintf(stderr, "no pseudo-terminal\n");
    return 1;
  }
  sciencemode2::Rehastim2Options options;
  options.port = peer.path();
  auto opened = sciencemode2::Rehastim2Stimulator::open(options);
  if (!opened) {
    std::fprintf(stderr, "%s\n", opened.error().c_str());
    return 1;
  }
  auto& stim = *opened.value();
  const MuscleArray charges{10.0, 0.0, 5.0, 20.0};

  std::vector<double> roundTrip;
  int unanswered = 0;
  auto next = Clock::now();
  for (int i = 0; i < updates; ++i) {
    std::this_thread::sleep_until(next);
    next += kTick;
    const std::uint64_t acked = stim.counts().acked;
    const auto t0 = Clock::now();
    stim.send(charges);
    while (stim.counts().acked == acked && Clock::now() - t0 < kTick) {
      std::this_thread::yield();
    }
    if (stim.counts().acked == acked) {
      ++unanswered;
    } else {
      roundTrip.push_back(since_ms(t0, Clock::now()));
    }
  }

  std::vector<double> stopLatency;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> phase_us(0, 39999);
  for (int i = 0; i < stops; ++i) {
    stim.send(charges);
    std::this_thread::sleep_for(std::chrono::microseconds(phase_us(rng)));
    const int before = peer.count(kStop);
    const auto t0 = Clock::now();
    stim.stopAll();
    while (peer.count(kStop) == before && Clock::now() - t0 < kTick) {
      std::this_thread::yield();
    }
    const auto packets = peer.packets();
    if (peer.count(kStop) > before) {
      const auto stop =
          std::find_if(packets.rbegin(), packets.rend(), [](const auto& p) { return p.command == kStop; });
      stopLatency.push_back(since_ms(t0, stop->received));
    }
  }
  report("update acknowledgement round trip", roundTrip);
  std::printf("updates without an acknowledgement within a tick: %d of %d\n", unanswered, updates);
  report("stopAll() to Stop read by the device", stopLatency);
  const auto c = stim.counts();
  std::printf("counts: sent %llu, acked %llu, nacked %llu, missing %llu, stops %llu\n",
              static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.acked),
              static_cast<unsigned long long>(c.nacked), static_cast<unsigned long long>(c.missing),
              static_cast<unsigned long long>(c.stops));
  return 0;
}
