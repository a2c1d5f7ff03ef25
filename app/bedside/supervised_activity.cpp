#include "app/bedside/supervised_activity.h"

#include <cstdio>

namespace reachstim::bedside {

namespace {
constexpr double kTrackerFresh_s = 0.2;
}  // namespace

SupervisedActivity::SupervisedActivity(ActivityKind kind, const Backends& backends,
                                       EmergencyStop& emergencyStop, const SafetyLimits& limits)
    : Activity(kind),
      backends_(backends),
      hands_(backends.hands),
      step_(*backends.stimulator, *backends.exoskeleton, *backends.tracker, emergencyStop, limits),
      telemetry_(std::make_unique<SpscQueue<TelemetryRecord, kTelemetryCapacity>>()),
      events_(std::make_unique<SpscQueue<Event, kEventCapacity>>()) {}

void SupervisedActivity::run(const TickContext& local) noexcept {
  if (local.index == 0 && backends_.hands) {
    // The previous activity may have left the simulated hands on the arm; this tick locks the brakes
    // (engaging within 30 ms, during which the unsupported arm sinks by a fraction of a degree).
    backends_.hands->releaseGuide();
  }
  step_.run(local, *this);
}

bool SupervisedActivity::placementCommand(const Command& command, double now_s) noexcept {
  switch (static_cast<SetupCommand>(command.kind)) {
    case SetupCommand::ReleaseBrakesForPlacement:
      // With simulated hands the hands place the arm; a busy procedure keeps its brakes.
      if (!backends_.hands && !busy()) {
        placement_.release(now_s);
      }
      return true;
    case SetupCommand::LockBrakesAfterPlacement:
      placement_.lock();
      return true;
    default:
      return false;
  }
}

ActuatorCommand SupervisedActivity::decide(const SensorFrame& frame, const TickContext& local) noexcept {
  const double now = local.now_s;
  if (frame.tracker.valid) {
    lastTrackerTime_s_ = now;
  }
  Command commands[8];
  const std::size_t n = mailbox_.drain(commands, 8);
  commands_ += static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (commands[i].is(CommandKind::TherapistReset)) {
      step_.therapistReset();
      events_->tryPush(Event::make(now, EventKind::Info, "therapist reset"));
    } else if (!step_.latched()) {
      if (!placementCommand(commands[i], now)) {
        handle(commands[i], frame, now);
      }
    }
  }
  if (busy()) {
    placement_.lock();  // a ramp or a recording that started decides the brakes itself
  }
  ActuatorCommand proposed = propose(frame, now);
  hands_.step(now, proposed);
  placement_.step(now, proposed);
  return proposed;
}

void SupervisedActivity::publish(const SupervisedOutput& output, TelemetryRecord& record,
                                 const TickContext& local) noexcept {
  const double now = local.now_s;
  if (hasEvent(output.event)) {
    events_->tryPush(output.event);
  }
  if (output.newly_latched) {
    onSafetyStop();
    placement_.lock();  // the safe command locked the brakes in this tick; they stay locked after a reset
    if (backends_.hands) {
      backends_.hands->releaseGuide();  // the brakes hold the arm; the simulated hands let go
    }
  }
  record.active_joint = output.latched ? -1 : activeJoint();
  telemetry_->tryPush(record);

  ActivityStatus status;
  status.time_s = now;
  status.latched = output.latched;
  status.stimulator_ack = output.frame.stimulator_ack;
  status.angles_valid = output.frame.angles_valid;
  status.tracker_fresh = lastTrackerTime_s_ >= 0.0 && now - lastTrackerTime_s_ <= kTrackerFresh_s;
  status.angles = output.frame.angles;
  status.charge_uC = output.command.charge_uC;
  status.brakes_locked = output.command.brakes_lock;
  status.hands = hands_.state();
  status.hands_timed_out = hands_.timedOut();
  status.brakes_reported = output.frame.brakes_locked;
  status.placement_released = placement_.released();
  status.placement_remaining_s = placement_.remaining_s(now);
  status.placement_timed_out = placement_.timedOut();
  status.commands = commands_;
  if (output.latched) {
    std::snprintf(status.fault.data(), status.fault.size(), "%s", step_.faultReason());
  }
  fill(status);
  Activity::publish(status);
}

}  // namespace reachstim::bedside
