#pragma once
// A fault drill armed while the bedside runs (the GUI's "Training > Fault drill" on the virtual patient):
// the same faults and the same FaultSchedule as `reachstim-cli trial --fault`, but armed from the GUI
// thread at any moment, "now" or after a delay, and applied by the session loop's tick before the current
// activity's step, so a set-up procedure and a trial meet it alike.
//
// Threads: arm(), requestRepair() and takeInjected() belong to the GUI thread (the single producer);
// apply() to the tick thread. Real-time safe: apply() neither allocates nor locks.

#include "app/bedside/fault_schedule.h"
#include "engine/runtime/latest_value.h"
#include "engine/runtime/spsc_queue.h"

#include <atomic>
#include <cstdint>

namespace reachstim::bedside {

class LiveFaultDrill {
 public:
  static constexpr std::size_t kMaxFaults = 64;  // armed over one drill, until repaired

  // GUI thread; allocates. `drill` is the backend's capability (the virtual patient); `emergencyStop` the
  // flag the session's supervised step watches. Both outlive this object.
  LiveFaultDrill(FaultDrill& drill, EmergencyStop& emergencyStop)
      : schedule_({}, &drill, emergencyStop, kMaxFaults) {}

  // GUI thread. `fault.time_s` is the delay from the tick that takes it (0: that very tick). false when
  // too many are waiting for the tick.
  bool arm(const FaultSpec& fault) noexcept { return armed_.tryPush(fault); }
  // GUI thread. By the next tick: every device repaired, every fault not injected yet dropped.
  void requestRepair() noexcept { repair_.store(true, std::memory_order_release); }
  // GUI thread. The fault injected last, when one was injected since the last call.
  bool takeInjected(FaultSpec* out) noexcept { return injected_.take(out); }
  // Any thread. Faults injected so far, and faults refused because the drill was full.
  std::uint64_t injectedCount() const noexcept { return count_.load(std::memory_order_acquire); }
  std::uint64_t refusedCount() const noexcept { return refused_.load(std::memory_order_acquire); }

  // Tick thread; real-time safe. `now_s` on the loop's own clock (it runs on across activities).
  void apply(double now_s) noexcept;

 private:
  FaultSchedule schedule_;  // tick thread only
  SpscQueue<FaultSpec, 16> armed_;
  std::atomic<bool> repair_{false};
  LatestValue<FaultSpec> injected_;
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace reachstim::bedside
