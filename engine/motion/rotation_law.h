#pragma once
// Shoulder horizontal rotation (paper 2.5.4): one virtual actuation u_r, integrated with constant slope
// c_r toward the sign of the error and saturated to [-max posterior, +max anterior], split onto the
// anterior (u_r > 0) and posterior (u_r < 0) deltoid by equations (13)-(14). No ramp-up: u_r(0) = 0.
// Tick thread only; RT-safe.

#include "engine/control/sign_integral.h"
#include "engine/motion/joint_law.h"

namespace reachstim::motion {

class RotationLaw final : public JointLaw {
 public:
  void configure(double slope_uC, double maxAnterior_uC, double maxPosterior_uC);

  double rampTarget() const override { return 0.0; }
  double rampDuration() const override { return 0.0; }
  void activate(double y0, double target) override;
  double step(double measured) override;
  double reference() const override { return target_; }
  bool referenceSettled() const override { return true; }
  bool saturated() const override { return law_.saturated(); }
  void applyCharges(double u, MuscleArray& charges) const override;
  void finish(double) override {}

 private:
  control::SignIntegralLaw law_{0.3, 0.0, 0.0};
  double target_ = 0.0;
};

}  // namespace reachstim::motion
