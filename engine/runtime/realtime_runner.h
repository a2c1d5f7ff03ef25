#pragma once
// RealtimeRunner: calls a TickHandler on a dedicated thread at a fixed period (25 Hz by default) on
// absolute deadlines, as STYLE.md item 5 asks:
//  - clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) with deadline += period, so there is no
//    cumulative drift, re-issued on EINTR (REALTIME_GAZE_TRACKING.md 1.1);
//  - SCHED_FIFO set with pthread_setschedparam from inside the thread, because QThread priorities do
//    not map to real-time priorities on Linux (STYLE.md 8.5); when that is refused (EPERM without
//    CAP_SYS_NICE or RLIMIT_RTPRIO, EINVAL for a bad priority; REALTIME_GAZE_TRACKING.md 1.2) the
//    thread runs on at SCHED_OTHER and schedulingWarning() says so, as Orocos does;
//  - optional mlockall(MCL_CURRENT | MCL_FUTURE) before the thread starts, a prefaulted stack, and
//    optional CPU affinity (REALTIME_GAZE_TRACKING.md 1.3);
//  - overrun policy: a tick that finishes after the next deadline is an overrun; the loop then skips
//    every period whose deadline has already passed and resumes on the next future one, so it never
//    bursts catch-up ticks. The next tick sees TickContext::overrun = true; the safety supervisor
//    decides what that means for the patient.
// Inside the loop: no allocation, no locks, no signals, no system calls other than the clock.

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/runtime/tick_handler.h"
#include "engine/runtime/timing_stats.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

namespace reachstim {

struct RealtimeOptions {
  double period_s = kSamplePeriod;  // 40 ms, the stimulation and control rate (paper 2.3)
  bool request_fifo = true;         // try SCHED_FIFO; false = stay SCHED_OTHER (with a warning)
  int priority = 80;                // SCHED_FIFO priority 1..99 (sched(7))
  bool lock_memory = false;         // mlockall, process-wide and kept after stop (CAP_IPC_LOCK/memlock)
  int cpu = -1;                     // pin the thread to this CPU; -1 = let the kernel choose
};

class RealtimeRunner {
 public:
  // Control thread; not real-time safe.
  explicit RealtimeRunner(const RealtimeOptions& options = {});
  // Control thread; stops and joins the thread if it still runs.
  ~RealtimeRunner();
  RealtimeRunner(const RealtimeRunner&) = delete;
  RealtimeRunner& operator=(const RealtimeRunner&) = delete;

  // Control thread; not real-time safe. Starts the loop and returns once the thread has set up its
  // scheduling, so realtimeGranted() and schedulingWarning() are final. Error if already running
  // or the period is not a positive finite number. The handler must outlive stop().
  Result<bool> start(TickHandler& handler);
  // Control thread, never from inside a tick; not real-time safe. Requests the stop and joins
  // (waits at most one period). Safe to call twice or without start().
  void stop();
  // Any thread; real-time safe.
  bool running() const noexcept { return running_.load(std::memory_order_acquire); }

  // Any thread, after start(); real-time safe. Whether the thread runs SCHED_FIFO at the priority asked.
  bool realtimeGranted() const noexcept { return granted_.load(std::memory_order_acquire); }
  // Any thread, after start(); real-time safe. "" when everything asked for was granted, else one
  // line per refusal for the GUI / CLI to show. Stable until the next start().
  const char* schedulingWarning() const noexcept { return warning_.data(); }

  // Any thread, after start(); real-time safe. Now on the ticks' clock (TickContext::now_s: seconds since
  // tick 0 was due, CLOCK_MONOTONIC; 0 before the first start()), e.g. to stamp what another thread saw
  // arrive.
  double elapsedSeconds() const noexcept;

  // Any thread; real-time safe (the reference; TimingStats::snapshot() itself allocates).
  const TimingStats& stats() const noexcept { return stats_; }
  // Any thread; real-time safe.
  const RealtimeOptions& options() const noexcept { return options_; }

 private:
  void loop(TickHandler* handler) noexcept;
  void setUpThread() noexcept;
  void warn(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));

  const RealtimeOptions options_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> ready_{false};
  std::atomic<bool> granted_{false};
  std::atomic<std::int64_t> originNs_{0};  // when tick 0 is due, CLOCK_MONOTONIC ns; set before ready_
  std::array<char, 512> warning_{};        // written before ready_, read after it
  TimingStats stats_;
};

}  // namespace reachstim
