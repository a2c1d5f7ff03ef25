#pragma once
// The one TickHandler the bedside's runner calls every 40 ms: it injects the fault drill's faults that are
// due (if a drill is armed), runs the current activity on the activity's own clock (tick 0 at time 0 when
// the activity starts), then advances the simulated world (if any) by one period, then lets the activity
// react (the simulated user). The GUI switches activities without
// a lock: it submits the next one into an atomic slot that the tick takes at its start; the tick hands the
// previous one back through a second slot, after which it never touches it again.
//
// Threads: submit() and collectRetired() belong to the GUI thread; tick() to the runner's thread;
// the queries to any thread. Real-time safe: no allocation, no lock, no system call in tick().

#include "app/bedside/activity.h"
#include "app/bedside/live_fault_drill.h"
#include "devices/interfaces/simulation_clock.h"
#include "engine/runtime/fast_runner.h"

#include <atomic>

namespace reachstim::bedside {

class ActivityLoop final : public PacedTickHandler {
 public:
  // GUI thread. `virtualClock`: the runner's times are exact multiples of the period (fast mode), so
  // activity times are computed as index * period, bit for bit what the VirtualClockRunner gives.
  // `clock`: the simulated world's clock, advanced after every tick (null on hardware). `drill`: faults
  // armed by the therapist, applied before each activity tick (null: no drill; it outlives the loop).
  ActivityLoop(SimulationClock* clock, bool virtualClock, LiveFaultDrill* drill = nullptr)
      : clock_(clock), virtualClock_(virtualClock), drill_(drill) {}

  // GUI thread. Hands `next` to the tick; false while the previous hand-over is not taken yet or the
  // retired activity not collected. The activity must live until collectRetired() returns it.
  bool submit(Activity* next) noexcept;
  // GUI thread. The activity the tick stopped running, or nullptr.
  Activity* collectRetired() noexcept { return retired_.exchange(nullptr, std::memory_order_acq_rel); }

  // Runner's thread; real-time safe.
  void tick(const TickContext& context) noexcept override;

  // Any thread; real-time safe. For the fast runner's pacing.
  bool fastForward() const noexcept override { return fastForward_.load(std::memory_order_acquire); }
  // Runner's thread, between ticks; real-time safe. Whether the GUI has fallen behind draining the current
  // activity's records (evaluated now, so a runner waiting on it sees the GUI catch up).
  bool backlogged() const noexcept override;
  std::uint64_t ticks() const noexcept { return ticks_.load(std::memory_order_acquire); }

 private:
  TickContext localContext(const TickContext& context) const noexcept;

  SimulationClock* clock_;
  const bool virtualClock_;
  LiveFaultDrill* const drill_;
  std::atomic<Activity*> next_{nullptr};
  std::atomic<Activity*> retired_{nullptr};
  Activity* current_ = nullptr;  // tick thread only
  TickContext start_;            // the runner's context of the current activity's first tick
  std::atomic<bool> fastForward_{false};
  std::atomic<std::uint64_t> ticks_{0};
};

}  // namespace reachstim::bedside
