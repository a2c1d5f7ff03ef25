#include "app/bedside/headless_bedside.h"

namespace reachstim::bedside {

HeadlessBedside::HeadlessBedside(const Backends& backends, const SafetyLimits& limits)
    : backends_(backends),
      step_(*backends.stimulator, *backends.exoskeleton, *backends.tracker, emergencyStop_, limits) {}

TickContext HeadlessBedside::nextContext() const {
  TickContext context;
  context.index = tickIndex_;
  context.now_s = time();
  context.scheduled_s = time();
  return context;
}

bool HeadlessBedside::placeArm(const JointArray& pose, double speed_rad_s, double timeout_s, bool letGo) {
  if (backends_.hands == nullptr) {
    return false;  // nobody to place the arm
  }
  ActuatorCommand released = ActuatorCommand::safe();
  released.brakes_lock = {false, false, false};
  hands().guideTo(pose, speed_rad_s);
  bool settled = false;
  for (double t = 0.0; t < timeout_s; t += kSamplePeriod) {
    if (!tick([&](const SensorFrame&) { return released; })) {
      hands().releaseGuide();  // a stop: the brakes hold the arm, the hands let go (as SupervisedActivity)
      return false;
    }
    if (hands().guideSettled()) {
      settled = true;
      break;
    }
  }
  wait(0.2);  // brakes engage while the therapist still holds the arm
  if (letGo) {
    hands().releaseGuide();
  }
  return settled;
}

void HeadlessBedside::wait(double seconds, const ActuatorCommand& command) {
  for (double t = 0.0; t < seconds; t += kSamplePeriod) {
    tick([&](const SensorFrame&) { return command; });
  }
}

}  // namespace reachstim::bedside
