#include "engine/motion/elbow_law.h"

namespace reachstim::motion {

void ElbowLaw::configure(double max_uC, const MotionConfig& config) {
  law_ = control::SignIntegralLaw(config.elbow_slope_uC, 0.0, max_uC);
  rampFraction_ = config.elbow_ramp_fraction;
  rampSeconds_ = config.elbow_ramp_s;
  speedBound_ = approachSpeedBound(config.elbow_speed_limit_rad_s, config);
}

void ElbowLaw::activate(double, double target) {
  target_ = target;
  law_.reset(rampTarget());
}

double ElbowLaw::step(double measured, double velocity) {
  return law_.step(speedBound_.drive(target_ - measured, velocity));
}

void ElbowLaw::applyCharges(double u, MuscleArray& charges) const {
  charges[index(Muscle::Biceps)] = u;
}

}  // namespace reachstim::motion
