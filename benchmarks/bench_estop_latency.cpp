// Emergency-stop latency: from EmergencyStop::raise() on a requesting thread (here the main thread, as
// the GUI's button, key and gaze icon or a UDP receiver would) to
//   (a) the RehaStim 1's Stop command arriving at the device: the backend (Rehastim1Stimulator) talks to
//       the fake RehaStim 1 of tests/devices/sciencemode1 on a pseudo-terminal, and the time is that of
//       the fake reading the 1-byte Stop from the pty;
//   (b) the exoskeleton board applying the brake lock: ExoBoardHost talks to the board side
//       (BoardFdRunner) on a second pty, and the time is that of the board driving all brakes locked.
// Both devices run under one SupervisedStep ticked at 25 Hz by the RealtimeRunner, stimulating with the
// elbow brake released, as in a trial. Each request lands at a random phase of the 40 ms tick; after it
// the tick latches, the benchmark resets (the therapist's reset, on the tick thread) and waits until
// stimulation and the released brake are back before the next request.
//
// Goal: median under 5 ms, never more than one 40 ms tick (the stop must not wait for the next tick).
// A pty has no USB: a real FTDI adapter adds its latency timer (1 ms when set) to (a).
//
//   bench_estop_latency [--requests N=1000] [--seed S=1]
#include "app/bedside/supervised_step.h"
#include "devices/exo_board/exoboard_board.h"
#include "devices/exo_board/exoboard_host.h"
#include "devices/sciencemode1/rehastim1_stimulator.h"
#include "engine/runtime/realtime_runner.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"
#include "tests/support/board_on_pty.h"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace reachstim;
using Clock = std::chrono::steady_clock;

namespace {

constexpr BrakeArray kElbowFree{true, true, false};

// The encoders and brake drivers behind the board: fixed angles, and when the board last locked all.
class BenchHardware final : public exoboard::BoardHardware {
 public:
  exoboard::EncoderReading readEncoders() override {
    exoboard::EncoderReading r;
    r.angles_rad = {0.3, 0.1, 0.6};
    return r;
  }
  void driveBrakes(const BrakeArray& lock) override {
    std::lock_guard guard(mutex_);
    driven_ = lock;
    if (lock == BrakeArray{true, true, true}) {
      ++locks_;
      lastLock_ = Clock::now();
    }
  }
  BrakeArray driven() const {
    std::lock_guard guard(mutex_);
    return driven_;
  }
  int locks() const {
    std::lock_guard guard(mutex_);
    return locks_;
  }
  Clock::time_point lastLock() const {
    std::lock_guard guard(mutex_);
    return lastLock_;
  }

 private:
  mutable std::mutex mutex_;
  BrakeArray driven_{true, true, true};
  int locks_ = 0;
  Clock::time_point lastLock_{};
};

class NoTracker final : public HandTracker {
 public:
  TrackerSample latest() override { return {}; }
};

// A trial's proposal: the biceps stimulated, the elbow brake released.
class Client final : public bedside::StepClient {
 public:
  ActuatorCommand decide(const SensorFrame&, const TickContext&) noexcept override {
    ActuatorCommand c;
    c.charge_uC[index(Muscle::Biceps)] = 5.0;
    c.brakes_lock = kElbowFree;
    return c;
  }
  void publish(const bedside::SupervisedOutput& output, TelemetryRecord&,
               const TickContext&) noexcept override {
    if (output.newly_latched && output.event.kind != EventKind::EmergencyStop) {
      otherLatches.fetch_add(1);  // e.g. missed acknowledgements on a loaded machine
    }
  }
  std::atomic<int> otherLatches{0};
};

class Tick final : public TickHandler {
 public:
  explicit Tick(bedside::SupervisedStep& step) : step_(step) {}
  void tick(const TickContext& context) noexcept override {
    if (resetRequested.exchange(false)) {
      step_.therapistReset();
    }
    step_.run(context, client);
  }
  std::atomic<bool> resetRequested{false};
  Client client;

 private:
  bedside::SupervisedStep& step_;
};

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

template <class Pred>
bool waitFor(Pred pred, int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!pred()) {
    if (Clock::now() > deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

void report(const char* what, std::vector<double> values_ms) {
  if (values_ms.empty()) {
    std::printf("  %s: no measurement\n", what);
    return;
  }
  std::sort(values_ms.begin(), values_ms.end());
  const auto at = [&](double p) { return values_ms[static_cast<std::size_t>(p * (values_ms.size() - 1))]; };
  std::printf("  %s: median %.2f ms, p99 %.2f ms, max %.2f ms (%zu requests)%s\n", what, at(0.5), at(0.99),
              values_ms.back(), values_ms.size(),
              at(0.5) < 5.0 && values_ms.back() <= 1000.0 * kSamplePeriod ? "" : "  -- GOAL MISSED");
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int requests = 1000;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--requests") {
      requests = std::atoi(argv[i + 1]);
    } else if (flag == "--seed") {
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (requests <= 0) {
    std::fprintf(stderr, "--requests must be positive\n");
    return 2;
  }

  sciencemode1::testing::FakeRehastim1 peer;
  BenchHardware hardware;
  support::BoardOnPty board(hardware);
  if (!peer.ok() || !board.ok()) {
    std::fprintf(stderr, "no pseudo-terminal\n");
    return 1;
  }

  sciencemode1::Rehastim1Options stimOptions;
  stimOptions.port = peer.path();
  auto stim = sciencemode1::Rehastim1Stimulator::open(stimOptions);
  if (!stim) {
    std::fprintf(stderr, "%s\n", stim.error().c_str());
    return 1;
  }
  exoboard::HostOptions hostOptions;
  hostOptions.port = board.path();
  auto exo = exoboard::ExoBoardHost::open(hostOptions);
  if (!exo) {
    std::fprintf(stderr, "%s\n", exo.error().c_str());
    return 1;
  }
  NoTracker tracker;
  SafetyLimits limits;
  limits.max_charge_uC = {20, 20, 20, 20};
  limits.angle_min = {-3, -3, -3};
  limits.angle_max = {3, 3, 3};
  EmergencyStop stop;
  bedside::SupervisedStep step(**stim, **exo, tracker, stop, limits);
  Tick tick(step);
  RealtimeRunner runner;
  if (auto started = runner.start(tick); !started) {
    std::fprintf(stderr, "%s\n", started.error().c_str());
    return 1;
  }

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> phase_ms(0.0, 1000.0 * kSamplePeriod);
  std::vector<double> stop_ms, brake_ms;
  int lost = 0;
  int otherLatchesReset = 0;
  for (int r = 0; r < requests; ++r) {
    // Stimulating with the elbow released again, two updates after the reset.
    // A tick that latched for another reason is reset again, and counted.
    const int updates = peer.count(sciencemode1::Command::Update);
    if (!waitFor(
            [&] {
              if (tick.client.otherLatches.load() > otherLatchesReset) {
                otherLatchesReset = tick.client.otherLatches.load();
                tick.resetRequested = true;
              }
              return !step.latched() && peer.count(sciencemode1::Command::Update) >= updates + 2 &&
                     hardware.driven() == kElbowFree;
            },
            2000)) {
      std::fprintf(stderr, "request %d: stimulation did not resume after the reset\n", r);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(phase_ms(random)));
    const int stopsBefore = peer.count(sciencemode1::Command::Stop);
    const int locksBefore = hardware.locks();
    const auto t0 = Clock::now();
    stop.raise(EStopSource::Button);
    const bool stopped = waitFor([&] { return peer.count(sciencemode1::Command::Stop) > stopsBefore; }, 1000);
    const bool locked = waitFor([&] { return hardware.locks() > locksBefore; }, 1000);
    if (stopped) {
      stop_ms.push_back(ms(peer.lastReceived(sciencemode1::Command::Stop) - t0));
    }
    if (locked) {
      brake_ms.push_back(ms(hardware.lastLock() - t0));
    }
    lost += (stopped ? 0 : 1) + (locked ? 0 : 1);
    waitFor([&] { return step.latched(); }, 1000);
    tick.resetRequested = true;
  }
  runner.stop();

  std::printf("bench_estop_latency: %d emergency stops at random phases of the 25 Hz tick (%s)\n", requests,
              runner.realtimeGranted() ? "tick SCHED_FIFO" : "tick SCHED_OTHER");
  std::printf("  goal: median < 5 ms, never more than one tick (40 ms)\n");
  report("raise() -> RehaStim 1 Stop byte at the device (pty)", stop_ms);
  report("raise() -> exoskeleton board locks the brakes (pty)", brake_ms);
  std::printf("  latched for another reason between requests (then reset): %d\n",
              tick.client.otherLatches.load());
  const auto c = (*stim)->counts();
  std::printf(
      "  not reached within 1 s: %d; RehaStim 1 acks: sent %llu acked %llu nacked %llu missing %llu\n", lost,
      static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.acked),
      static_cast<unsigned long long>(c.nacked), static_cast<unsigned long long>(c.missing));
  exo.value().reset();  // the board host locks the brakes, the stimulator sends Stop
  stim.value().reset();
  return 0;
}
