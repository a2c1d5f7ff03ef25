#include "engine/motion/rotation_law.h"

namespace reachstim::motion {

void RotationLaw::configure(double slope_uC, double maxAnterior_uC, double maxPosterior_uC,
                            double learnedRamp_s) {
  law_ = control::SignIntegralLaw(slope_uC, -maxPosterior_uC, maxAnterior_uC);
  learnedRamp_s_ = learnedRamp_s;
}

void RotationLaw::activate(double, double target) {
  target_ = target;
  law_.reset(rampTarget());
}

double RotationLaw::step(double measured) {
  return law_.step(target_ - measured);
}

void RotationLaw::applyCharges(double u, MuscleArray& charges) const {
  const auto split = control::splitRotation(u);
  charges[index(Muscle::DeltoidAnterior)] = split.anterior;
  charges[index(Muscle::DeltoidPosterior)] = split.posterior;
}

}  // namespace reachstim::motion
