#pragma once
// One engine activity the session loop runs on the tick thread: a set-up procedure (thresholds, 12 poses,
// step response, teach-in), a task trial, or holding the arm. The GUI creates it (allocating), hands it to
// the ActivityLoop, and from then on talks to it only through lock-free paths:
//   GUI -> tick:  post() into a CommandMailbox (therapist clicks), the EmergencyStop flag;
//   tick -> GUI:  SPSC queues of telemetry and events, a LatestValue status box, atomic counters.
// Every tick publishes exactly one telemetry record, so record k of an activity is its tick k.
//
// Threads: the constructor, post(), the drain*() consumers and the GUI-side log belong to the GUI thread;
// tick() and afterAdvance() to the tick thread; ticksStarted() and backlog() to any thread.

#include "app/bedside/activity_status.h"
#include "engine/common/telemetry.h"
#include "engine/runtime/command_mailbox.h"
#include "engine/runtime/latest_value.h"
#include "engine/runtime/tick_handler.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace reachstim::bedside {

// Therapist commands for the set-up activities (mailbox codes; the task commands use 100..).
enum class SetupCommand : std::uint16_t {
  PlaceArm = 200,    // values = pose (rad); argument 1 = lock and let go once there, 0 = keep holding
  LockAndLetGo,      // the hands lock the brakes and let go
  StartMuscle,       // argument = index(Muscle): ramp it from zero
  MotionVisible,     // onset seen at the current charge
  MaximumTolerated,  // the user's limit: the current charge is the maximum
  StopRamp,
  RecordPose,  // argument = pose index
  StartStep,
  StopStep,
  Teach,  // argument = kTeachRest / kTeachMouth: average the held pose
  // Without simulated hands (a real exoskeleton): the therapist places the arm by hand
  // (placement_brakes.h). Ignored by a backend that has the hands.
  ReleaseBrakesForPlacement,
  LockBrakesAfterPlacement,
};

// Any thread; real-time safe.
Command makeCommand(SetupCommand kind, int argument = -1, const JointArray& values = {});

// What the GUI has drained from one activity (GUI thread only).
struct ActivityLog {
  std::vector<TelemetryRecord> telemetry;
  std::vector<Event> events;
  ActivityStatus status;  // the newest status
  bool hasStatus = false;
};

class Activity {
 public:
  // GUI thread.
  explicit Activity(ActivityKind kind);
  virtual ~Activity() = default;
  Activity(const Activity&) = delete;
  Activity& operator=(const Activity&) = delete;

  // Any thread.
  ActivityKind kind() const { return kind_; }
  std::uint32_t id() const { return id_; }

  // Tick thread; real-time safe. One tick on the activity's own clock (index 0 = its first tick): read the
  // devices, decide, supervise, write, publish one telemetry record and the status.
  void tick(const TickContext& local) noexcept;
  // Tick thread; real-time safe. After the loop advanced the virtual patient by one period.
  virtual void afterAdvance(const TickContext& local) noexcept { (void)local; }

  // Any thread; real-time safe. Whether the fast runner may run this activity faster than real time.
  virtual bool fastForward() const noexcept { return true; }
  // Any thread; real-time safe. Records waiting in the telemetry queue (the fast runner waits when the
  // GUI falls behind, so nothing it shows or exports is dropped).
  virtual std::size_t backlog() const noexcept = 0;
  // Any thread; real-time safe. Ticks this activity has started: ticks with index >= the value read just
  // after raising the emergency stop are guaranteed to see it.
  std::uint64_t ticksStarted() const noexcept { return ticks_.load(std::memory_order_seq_cst); }

  // GUI thread (the consumer). Move waiting records into out.
  virtual std::size_t drainTelemetry(TelemetryRecord* out, std::size_t max) noexcept = 0;
  virtual std::size_t drainEvents(Event* out, std::size_t max) noexcept = 0;
  // GUI thread. Records lost because the queue was full (display only; 0 in a healthy session).
  virtual std::uint64_t telemetryDropped() const noexcept = 0;
  // GUI thread. The newest status, if one was published since the last call.
  bool takeStatus(ActivityStatus* out) noexcept { return status_.take(out); }

  // GUI thread. A therapist command; false when the mailbox is full or the activity has no such command.
  virtual bool post(const Command& command) = 0;
  // GUI thread. The therapist's explicit reset of the safe state (clears the emergency stop too).
  virtual bool requestReset() = 0;

  // GUI thread. What the session controller has drained so far.
  ActivityLog& log() { return log_; }
  const ActivityLog& log() const { return log_; }

 protected:
  // Tick thread; real-time safe. The activity's own work for one tick.
  virtual void run(const TickContext& local) noexcept = 0;
  // Tick thread; real-time safe.
  void publish(ActivityStatus& status) noexcept;

 private:
  const ActivityKind kind_;
  const std::uint32_t id_;
  std::atomic<std::uint64_t> ticks_{0};
  LatestValue<ActivityStatus> status_;
  ActivityLog log_;
};

}  // namespace reachstim::bedside
