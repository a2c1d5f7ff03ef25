#include "app/session/bedside.h"

#include "app/session/sensor_reading.h"

namespace reachstim::session {

Bedside::Bedside(sim::VirtualPatient& patient, const SafetyLimits& limits)
    : patient_(patient), supervisor_(std::make_unique<SafetySupervisor>(limits, emergencyStop_)) {}

void Bedside::setLimits(const SafetyLimits& limits) {
  const bool latched = supervisor_->latched();
  supervisor_ = std::make_unique<SafetySupervisor>(limits, emergencyStop_);
  if (latched) {
    emergencyStop_.raise(EStopSource::Software);
  }
}

SensorFrame Bedside::read() {
  return readSensors(patient_, patient_, lastAck_, time());
}

bool Bedside::apply(const SensorFrame& frame, const ActuatorCommand& proposed) {
  TickContext context;
  context.index = tickIndex_;
  context.now_s = time();
  context.scheduled_s = time();
  Event event;
  const ActuatorCommand command = supervisor_->supervise(frame, proposed, context, &event);
  lastAck_ = patient_.send(command.charge_uC);
  patient_.setBrakes(command.brakes_lock);
  patient_.advance(kSamplePeriod);
  ++tickIndex_;
  return !supervisor_->latched();
}

bool Bedside::placeArm(const JointArray& pose, double speed_rad_s, double timeout_s) {
  ActuatorCommand released = ActuatorCommand::safe();
  released.brakes_lock = {false, false, false};
  patient_.guideTo(pose, speed_rad_s);
  bool settled = false;
  for (double t = 0.0; t < timeout_s; t += kSamplePeriod) {
    if (!apply(read(), released)) {
      break;
    }
    if (patient_.guideSettled()) {
      settled = true;
      break;
    }
  }
  wait(0.2);  // brakes engage while the therapist still holds the arm
  patient_.releaseGuide();
  return settled;
}

void Bedside::wait(double seconds, const ActuatorCommand& command) {
  for (double t = 0.0; t < seconds; t += kSamplePeriod) {
    apply(read(), command);
  }
}

}  // namespace reachstim::session
