#include "engine/motion/rotation_law.h"

namespace reachstim::motion {

void RotationLaw::configure(double slope_uC, double maxAnterior_uC, double maxPosterior_uC,
                            double learnedRamp_s, const ApproachSpeedBound& speedBound) {
  law_ = control::SignIntegralLaw(slope_uC, -maxPosterior_uC, maxAnterior_uC);
  learnedRamp_s_ = learnedRamp_s;
  speedBound_ = speedBound;
}

void RotationLaw::activate(double, double target) {
  target_ = target;
  law_.reset(rampTarget());
}

double RotationLaw::step(double measured, double velocity) {
  return law_.step(speedBound_.drive(target_ - measured, velocity));
}

void RotationLaw::applyCharges(double u, MuscleArray& charges) const {
  const auto split = control::splitRotation(u);
  charges[index(Muscle::DeltoidAnterior)] = split.anterior;
  charges[index(Muscle::DeltoidPosterior)] = split.posterior;
}

}  // namespace reachstim::motion
