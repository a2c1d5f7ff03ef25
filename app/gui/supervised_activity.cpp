#include "app/gui/supervised_activity.h"

#include <cmath>
#include <cstring>

namespace reachstim::gui {

namespace {
constexpr double kTrackerFresh_s = 0.2;
}  // namespace

SupervisedActivity::SupervisedActivity(ActivityKind kind, sim::VirtualPatient& patient,
                                       EmergencyStop& emergencyStop, const SafetyLimits& limits)
    : Activity(kind),
      patient_(patient),
      hands_(patient),
      supervisor_(limits, emergencyStop),
      telemetry_(std::make_unique<SpscQueue<TelemetryRecord, kTelemetryCapacity>>()),
      events_(std::make_unique<SpscQueue<Event, kEventCapacity>>()) {}

void SupervisedActivity::run(const TickContext& local) noexcept {
  const double now = local.now_s;
  if (local.index == 0) {
    // The previous activity may have left the simulated hands on the arm; this tick locks the brakes
    // (engaging within 30 ms, during which the unsupported arm sinks by a fraction of a degree).
    patient_.releaseGuide();
  }
  SensorFrame frame;
  frame.time_s = now;
  const ExoskeletonReading exo = patient_.read();
  frame.angles = exo.angles;
  frame.angles_valid = exo.valid;
  frame.brakes_locked = exo.brakes_locked;
  frame.stimulator_ack = lastAck_;
  frame.tracker = patient_.latest();
  if (frame.tracker.valid) {
    lastTrackerTime_s_ = patient_.time();
  }

  Command commands[8];
  const std::size_t n = mailbox_.drain(commands, 8);
  commands_ += static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (commands[i].is(CommandKind::TherapistReset)) {
      supervisor_.therapistReset();
      events_->tryPush(Event::make(now, EventKind::Info, "therapist reset"));
    } else if (!supervisor_.latched()) {
      handle(commands[i], frame, now);
    }
  }

  ActuatorCommand proposed = propose(frame, now);
  hands_.step(now, proposed);
  Event event;
  const ActuatorCommand command = supervisor_.supervise(frame, proposed, local, &event);
  if (hasEvent(event)) {
    events_->tryPush(event);
  }
  const bool latched = supervisor_.latched();
  if (latched && !wasLatched_) {
    onSafetyStop();
    patient_.releaseGuide();  // the brakes hold the arm; the simulated hands let go
  }
  wasLatched_ = latched;
  lastAck_ = patient_.send(command.charge_uC);
  patient_.setBrakes(command.brakes_lock);

  TelemetryRecord record;
  record.time_s = now;
  record.angles = frame.angles;
  record.charge_uC = command.charge_uC;
  record.brakes_locked = command.brakes_lock;
  record.tracker_valid = frame.tracker.valid;
  record.tracker_k = {frame.tracker.hand_k.x(), frame.tracker.hand_k.y(), frame.tracker.hand_k.z()};
  record.active_joint = latched ? -1 : activeJoint();
  telemetry_->tryPush(record);

  ActivityStatus status;
  status.time_s = now;
  status.latched = latched;
  status.stimulator_ack = frame.stimulator_ack;
  status.angles_valid = frame.angles_valid;
  status.tracker_fresh = lastTrackerTime_s_ >= 0.0 && patient_.time() - lastTrackerTime_s_ <= kTrackerFresh_s;
  status.angles = frame.angles;
  status.charge_uC = command.charge_uC;
  status.brakes_locked = command.brakes_lock;
  status.hands = hands_.state();
  status.hands_timed_out = hands_.timedOut();
  status.commands = commands_;
  if (latched) {
    std::snprintf(status.fault.data(), status.fault.size(), "%s", supervisor_.lastFaultReason());
  }
  fill(status);
  publish(status);
}

}  // namespace reachstim::gui
