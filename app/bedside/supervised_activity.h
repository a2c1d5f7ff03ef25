#pragma once
// The tick of every set-up activity, one SupervisedStep driven by the therapist's clicks: read the
// devices, apply the commands that arrived, let the simulated hands (virtual patient) or the therapist's
// brake release for placement (hardware, placement_brakes.h) or the procedure propose the outputs,
// pass them through the safety supervisor, write charges and brakes, publish one telemetry record and the
// status. Subclasses only decide.
//
// Threads: as Activity. The hooks below run on the tick thread and must be real-time safe.

#include "app/bedside/activity.h"
#include "app/bedside/backends.h"
#include "app/bedside/placement_brakes.h"
#include "app/bedside/simulated_hands.h"
#include "app/bedside/supervised_step.h"
#include "engine/runtime/spsc_queue.h"

#include <memory>

namespace reachstim::bedside {

class SupervisedActivity : public Activity, private StepClient {
 public:
  static constexpr std::size_t kTelemetryCapacity = 8192;  // 5 min at 25 Hz if nobody drains
  static constexpr std::size_t kEventCapacity = 512;

  // GUI thread. The devices and the stop flag must outlive the activity.
  SupervisedActivity(ActivityKind kind, const Backends& backends, EmergencyStop& emergencyStop,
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
  // Whether the procedure is stimulating or measuring, so the brakes may not be released for placement.
  virtual bool busy() const noexcept { return false; }

  const Backends backends_;
  SimulatedHands hands_;
  PlacementBrakes placement_;  // only without simulated hands (real hardware)

 private:
  void run(const TickContext& local) noexcept final;
  // The placement brake commands, common to every set-up activity; false for any other command.
  bool placementCommand(const Command& command, double now_s) noexcept;
  ActuatorCommand decide(const SensorFrame& frame, const TickContext& local) noexcept override;
  void publish(const SupervisedOutput& output, TelemetryRecord& record,
               const TickContext& local) noexcept override;

  SupervisedStep step_;
  CommandMailbox<32> mailbox_;
  std::unique_ptr<SpscQueue<TelemetryRecord, kTelemetryCapacity>> telemetry_;
  std::unique_ptr<SpscQueue<Event, kEventCapacity>> events_;
  double lastTrackerTime_s_ = -1.0;
  std::uint32_t commands_ = 0;
};

// Holds the arm: everything locked, nothing stimulated, the devices and the supervisor watched. Runs
// at real-time pace even in the fast mode (nothing happens that is worth fast-forwarding).
class HoldActivity final : public SupervisedActivity {
 public:
  // GUI thread.
  HoldActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits)
      : SupervisedActivity(ActivityKind::Hold, backends, emergencyStop, limits) {}
  bool fastForward() const noexcept override { return false; }

 private:
  void handle(const Command&, const SensorFrame&, double) noexcept override {}
  ActuatorCommand propose(const SensorFrame&, double) noexcept override { return ActuatorCommand::safe(); }
  void fill(ActivityStatus&) const noexcept override {}
};

}  // namespace reachstim::bedside
