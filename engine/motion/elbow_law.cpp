#include "engine/motion/elbow_law.h"

namespace reachstim::motion {

void ElbowLaw::configure(double max_uC, const MotionConfig& config) {
  law_ = control::SignIntegralLaw(config.elbow_slope_uC, 0.0, max_uC);
  rampFraction_ = config.elbow_ramp_fraction;
  rampSeconds_ = config.elbow_ramp_s;
}

void ElbowLaw::activate(double, double target) {
  target_ = target;
  law_.reset(rampTarget());
}

double ElbowLaw::step(double measured) {
  return law_.step(target_ - measured);
}

void ElbowLaw::applyCharges(double u, MuscleArray& charges) const {
  charges[index(Muscle::Biceps)] = u;
}

}  // namespace reachstim::motion
