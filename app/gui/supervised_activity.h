#pragma once
// The tick of every set-up activity on the virtual patient, the same pipeline as app/session/bedside.cpp
// but driven by the therapist's clicks: read the devices, apply the commands that arrived, let the
// simulated hands or the procedure propose the outputs, pass them through the safety supervisor, write
// charges and brakes, publish one telemetry record and the status. Subclasses only decide.
//
// Threads: as Activity. The hooks below run on the tick thread and must be real-time safe.

#include "app/gui/activity.h"
#include "app/gui/simulated_hands.h"
#include "engine/runtime/spsc_queue.h"
#include "engine/safety/supervisor.h"

#include <memory>

namespace reachstim::gui {

class SupervisedActivity : public Activity {
 public:
  static constexpr std::size_t kTelemetryCapacity = 8192;  // 5 min at 25 Hz if nobody drains
  static constexpr std::size_t kEventCapacity = 512;

  // GUI thread. The patient and the stop flag must outlive the activity.
  SupervisedActivity(ActivityKind kind, sim::VirtualPatient& patient, EmergencyStop& emergencyStop,
                     const SafetyLimits& limits);

  std::size_t backlog() const noexcept override { return telemetry_->sizeApprox(); }
  std::size_t drainTelemetry(TelemetryRecord* out, std::size_t max) noexcept override {
    return telemetry_->popBatch(out, max);
  }
  std::size_t drainEvents(Event* out, std::size_t max) noexcept override {
    return events_->popBatch(out, max);
  }
  std::uint64_t telemetryDropped() const noexcept override { return telemetry_->dropped(); }
  bool post(const Command& command) override { return mailbox_.post(command); }
  bool requestReset() override { return mailbox_.post(Command::of(CommandKind::TherapistReset)); }

 protected:
  // Tick thread hooks (real-time safe). A command from the therapist.
  virtual void handle(const Command& command, const SensorFrame& frame, double now_s) noexcept = 0;
  // The outputs the procedure wants this tick (the hands override them while they decide the brakes).
  virtual ActuatorCommand propose(const SensorFrame& frame, double now_s) noexcept = 0;
  // The supervisor latched: stop the procedure.
  virtual void onSafetyStop() noexcept {}
  // The procedure's section of the status.
  virtual void fill(ActivityStatus& status) const noexcept = 0;
  // index(Joint) the procedure works on this tick (telemetry active_joint), -1 for none.
  virtual int activeJoint() const noexcept { return -1; }

  sim::VirtualPatient& patient_;
  SimulatedHands hands_;

 private:
  void run(const TickContext& local) noexcept final;

  SafetySupervisor supervisor_;
  CommandMailbox<32> mailbox_;
  std::unique_ptr<SpscQueue<TelemetryRecord, kTelemetryCapacity>> telemetry_;
  std::unique_ptr<SpscQueue<Event, kEventCapacity>> events_;
  bool lastAck_ = true;
  double lastTrackerTime_s_ = -1.0;
  bool wasLatched_ = false;
  std::uint32_t commands_ = 0;
};

// Holds the arm: everything locked, nothing stimulated, the devices and the supervisor watched. Runs
// at real-time pace even in the fast mode (nothing happens that is worth fast-forwarding).
class HoldActivity final : public SupervisedActivity {
 public:
  // GUI thread.
  HoldActivity(sim::VirtualPatient& patient, EmergencyStop& emergencyStop, const SafetyLimits& limits)
      : SupervisedActivity(ActivityKind::Hold, patient, emergencyStop, limits) {}
  bool fastForward() const noexcept override { return false; }

 private:
  void handle(const Command&, const SensorFrame&, double) noexcept override {}
  ActuatorCommand propose(const SensorFrame&, double) noexcept override { return ActuatorCommand::safe(); }
  void fill(ActivityStatus&) const noexcept override {}
};

}  // namespace reachstim::gui
