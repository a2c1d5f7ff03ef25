#include "app/bedside/supervised_step.h"

#include "app/bedside/stop_reactions.h"

namespace reachstim::bedside {

SupervisedStep::SupervisedStep(Stimulator& stimulator, Exoskeleton& exoskeleton, HandTracker& tracker,
                               EmergencyStop& emergencyStop, const SafetyLimits& limits)
    : stimulator_(stimulator),
      exoskeleton_(exoskeleton),
      tracker_(tracker),
      emergencyStop_(emergencyStop),
      supervisor_(std::make_unique<SafetySupervisor>(limits, emergencyStop)) {
  addStopReactions(emergencyStop_, stimulator_, &exoskeleton_);
  if (const auto acks = stimulator_.acknowledgements()) {
    nackedSeen_ = acks->nacked;  // refusals before this step (while opening) are the opener's business
  }
}

void SupervisedStep::setLimits(const SafetyLimits& limits) {
  const bool wasLatched = supervisor_->latched();
  supervisor_ = std::make_unique<SafetySupervisor>(limits, emergencyStop_);
  if (wasLatched) {
    emergencyStop_.raise(EStopSource::Software);  // the new supervisor latches on its first tick
  }
}

SensorFrame SupervisedStep::read(double now_s) noexcept {
  SensorFrame frame;
  const ExoskeletonReading exo = exoskeleton_.read();
  // The device's own sample time, so a frozen device shows as stale to the supervisor.
  frame.time_s = exo.sample_time_s >= 0.0 ? exo.sample_time_s : now_s;
  frame.angles = exo.angles;
  frame.angles_valid = exo.valid;
  frame.brakes_locked = exo.brakes_locked;
  frame.stimulator_ack = lastAck_;
  frame.stimulator_refused = lastRefused_;
  // A vanished port is known at once (the backend's I/O thread saw it): the supervisor stops in this
  // tick instead of waiting for missed acknowledgements or stale angles.
  frame.device_lost = !stimulator_.connected()    ? "stimulator"
                      : !exoskeleton_.connected() ? "exoskeleton"
                                                  : nullptr;
  frame.tracker = tracker_.latest();
  return frame;
}

void SupervisedStep::run(const TickContext& context, StepClient& client) noexcept {
  SupervisedOutput out;
  out.frame = read(context.now_s);
  const ActuatorCommand proposed = client.decide(out.frame, context);

  const bool wasLatched = supervisor_->latched();
  out.command = supervisor_->supervise(out.frame, proposed, context, &out.event);
  out.latched = supervisor_->latched();
  out.newly_latched = out.latched && !wasLatched;

  lastAck_ = stimulator_.send(out.command.charge_uC);
  // A negative acknowledgement is the device's own "no" (SCIENCEMODE.md 4.1): the next tick stops.
  if (const auto acks = stimulator_.acknowledgements()) {
    lastRefused_ = acks->nacked > nackedSeen_;
    nackedSeen_ = acks->nacked;
  }
  if (out.latched) {
    stimulator_.stopAll();  // a stimulator that stopped acknowledging may not have applied the zeros
  }
  exoskeleton_.setBrakes(out.command.brakes_lock);
  if (!out.latched && emergencyStop_.raised()) {
    // Raised after the supervisor looked: its reactions may have run before the writes above, which
    // would undo them until the next tick. Repeat them after the writes.
    stimulator_.stopAll();
    exoskeleton_.lockAllBrakes();
  }

  TelemetryRecord record;
  record.time_s = context.now_s;
  record.angles = out.frame.angles;
  record.charge_uC = out.command.charge_uC;
  record.brakes_locked = out.command.brakes_lock;
  record.tracker_valid = out.frame.tracker.valid;
  const Eigen::Vector3d& hand = out.frame.tracker.hand_k;
  record.tracker_k = {hand.x(), hand.y(), hand.z()};
  client.publish(out, record, context);
}

}  // namespace reachstim::bedside
