#pragma once
// Shoulder horizontal rotation (paper 2.5.4): one virtual actuation u_r, integrated with constant slope
// c_r toward the sign of the error and saturated to [-max posterior, +max anterior], split onto the
// anterior (u_r > 0) and posterior (u_r < 0) deltoid by equations (13)-(14). No ramp-up: u_r(0) = 0, unless
// a learned start (movement_learning.h) is set: then a short ramp to it with the brake locked.
// Tick thread only; RT-safe.

#include "engine/control/sign_integral.h"
#include "engine/motion/approach_speed.h"
#include "engine/motion/joint_law.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

class RotationLaw final : public JointLaw {
 public:
  // learnedRamp_s: how long the ramp to a learned start takes (the paper's law has no ramp); speedBound:
  // beyond the paper, none by default.
  void configure(double slope_uC, double maxAnterior_uC, double maxPosterior_uC, double learnedRamp_s = 0.5,
                 const ApproachSpeedBound& speedBound = {});

  double rampTarget() const override { return std::isfinite(learned_) ? learned_ : 0.0; }
  double rampDuration() const override { return rampTarget() != 0.0 ? learnedRamp_s_ : 0.0; }
  void activate(double y0, double target) override;
  double step(double measured, double velocity) override;
  double reference() const override { return target_; }
  bool referenceSettled() const override { return true; }
  bool saturated() const override { return law_.saturated(); }
  void applyCharges(double u, MuscleArray& charges) const override;
  void finish(double) override { learned_ = std::nan(""); }
  bool learnable() const override { return true; }
  double ownStart() const override { return 0.0; }
  double lowerBound() const override { return law_.lower(); }
  double upperBound() const override { return law_.upper(); }
  void setLearnedStart(double uC) override {
    learned_ = std::isfinite(uC) ? std::clamp(uC, law_.lower(), law_.upper()) : std::nan("");
  }

 private:
  control::SignIntegralLaw law_{0.3, 0.0, 0.0};
  ApproachSpeedBound speedBound_;
  double target_ = 0.0;
  double learned_ = std::nan("");
  double learnedRamp_s_ = 0.5;
};

}  // namespace reachstim::motion
