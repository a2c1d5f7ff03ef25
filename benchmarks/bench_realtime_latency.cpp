// Wake-up latency of the RealtimeRunner at 25 Hz, measured like cyclictest (wake-up time minus the
// absolute deadline, 1 us histogram; REALTIME_GAZE_TRACKING.md 1.8), while the tick does what the
// real one does around the controllers: drains the command mailbox, runs the safety supervisor and
// publishes a TelemetryRecord into an SPSC ring that a GUI-like thread drains in batches.
//
//   bench_realtime_latency [--seconds S=60] [--priority P=80] [--period-ms T=40] [--cpu N]
//                          [--no-mlock] [--no-fifo] [--hold-dma-latency]
//
// --hold-dma-latency writes 0 to /dev/cpu_dma_latency for the run, as cyclictest does by default;
// when both run at the same time the request is system-wide anyway.
#include "engine/common/telemetry.h"
#include "engine/common/tick_io.h"
#include "engine/runtime/command_mailbox.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/runtime/spsc_queue.h"
#include "engine/safety/supervisor.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>

using namespace reachstim;

namespace {

SafetyLimits benchLimits() {
  SafetyLimits l;
  l.max_charge_uC = {30, 30, 30, 30};
  l.angle_min = {-2, -2, -2};
  l.angle_max = {2, 2, 2};
  l.max_consecutive_overruns = 1 << 30;  // measure, do not latch
  return l;
}

class BenchTick : public TickHandler {
 public:
  explicit BenchTick(EmergencyStop& estop) : supervisor_(benchLimits(), estop) {}

  void tick(const TickContext& context) noexcept override {
    Command commands[8];
    mailbox.drain(commands, 8);
    SensorFrame frame;
    frame.time_s = context.now_s;
    frame.angles = {0.1, 0.2, 0.3};
    frame.angles_valid = true;
    frame.stimulator_ack = true;
    ActuatorCommand proposed;
    proposed.charge_uC = {5, 0, 0, 12};
    Event event;
    const ActuatorCommand applied = supervisor_.supervise(frame, proposed, context, &event);
    TelemetryRecord record;
    record.time_s = context.now_s;
    record.angles = frame.angles;
    record.charge_uC = applied.charge_uC;
    telemetry->tryPush(record);
  }

  CommandMailbox<16> mailbox;
  std::unique_ptr<SpscQueue<TelemetryRecord, 1024>> telemetry =
      std::make_unique<SpscQueue<TelemetryRecord, 1024>>();

 private:
  SafetySupervisor supervisor_;
};

bool argIs(const char* arg, const char* name) {
  return std::strcmp(arg, name) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60.0;
  double periodMs = 40.0;
  RealtimeOptions options;
  options.lock_memory = true;  // like cyclictest -m
  bool holdDma = false;
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (argIs(argv[i], "--seconds") && hasValue) {
      seconds = std::atof(argv[++i]);
    } else if (argIs(argv[i], "--priority") && hasValue) {
      options.priority = std::atoi(argv[++i]);
    } else if (argIs(argv[i], "--period-ms") && hasValue) {
      periodMs = std::atof(argv[++i]);
    } else if (argIs(argv[i], "--cpu") && hasValue) {
      options.cpu = std::atoi(argv[++i]);
    } else if (argIs(argv[i], "--no-mlock")) {
      options.lock_memory = false;
    } else if (argIs(argv[i], "--no-fifo")) {
      options.request_fifo = false;
    } else if (argIs(argv[i], "--hold-dma-latency")) {
      holdDma = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--seconds S] [--priority P] [--period-ms T] [--cpu N] [--no-mlock] "
                   "[--no-fifo] [--hold-dma-latency]\n",
                   argv[0]);
      return 2;
    }
  }
  if (!(seconds > 0.0)) {
    std::fprintf(stderr, "--seconds must be positive\n");
    return 2;
  }
  options.period_s = periodMs / 1000.0;

  int dmaFd = -1;
  if (holdDma) {
    dmaFd = open("/dev/cpu_dma_latency", O_WRONLY);
    const std::int32_t zero = 0;
    if (dmaFd < 0 || write(dmaFd, &zero, sizeof(zero)) != sizeof(zero)) {
      std::fprintf(stderr, "warning: could not hold /dev/cpu_dma_latency at 0 us\n");
    }
  }

  EmergencyStop estop;
  BenchTick tick(estop);
  RealtimeRunner runner(options);
  auto started = runner.start(tick);
  if (!started.ok()) {
    std::fprintf(stderr, "%s\n", started.error().c_str());
    return 2;
  }
  // A GUI-like consumer: drains the telemetry ring in batches every 40 ms.
  std::atomic<bool> stopConsumer{false};
  std::uint64_t consumed = 0;
  std::thread consumer([&] {
    TelemetryRecord batch[64];
    while (!stopConsumer.load()) {
      while (std::size_t n = tick.telemetry->popBatch(batch, 64)) {
        consumed += n;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  runner.stop();
  stopConsumer.store(true);
  consumer.join();
  if (dmaFd >= 0) {
    close(dmaFd);
  }

  const TimingSnapshot s = runner.stats().snapshot();
  std::printf("bench_realtime_latency: %.0f s at %.1f ms period\n", seconds, periodMs);
  std::printf("sched_fifo: %s (priority %d)\n", runner.realtimeGranted() ? "granted" : "refused",
              options.priority);
  if (runner.schedulingWarning()[0] != '\0') {
    std::printf("warning: %s\n", runner.schedulingWarning());
  }
  std::printf("ticks: %llu\n", static_cast<unsigned long long>(s.ticks));
  std::printf("wakeup_latency_us: min %.1f p50 %.0f p99 %.0f max %.1f mean %.1f (over 10 ms: %llu)\n",
              s.latency_min_us, s.latency_p50_us, s.latency_p99_us, s.latency_max_us, s.latency_mean_us,
              static_cast<unsigned long long>(s.latency_overflow));
  std::printf("overruns: %llu (skipped periods %llu)\n", static_cast<unsigned long long>(s.overruns),
              static_cast<unsigned long long>(s.skipped_periods));
  std::printf("tick_exec_us: mean %.1f max %.1f\n", s.exec_mean_us, s.exec_max_us);
  std::printf("telemetry: consumed %llu dropped %llu\n", static_cast<unsigned long long>(consumed),
              static_cast<unsigned long long>(tick.telemetry->dropped()));
  return 0;
}
