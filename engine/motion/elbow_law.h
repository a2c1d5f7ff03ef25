#pragma once
// Elbow flexion/extension (paper 2.5.5): the biceps charge is integrated with constant slope c_e toward
// the sign of the error within [0, max tolerated] (equation 16). Before the brake is released the charge
// ramps in 1 s to a share of the intensity the previous activation ended with (the paper's 50 %; ours the
// whole, MotionConfig::elbow_ramp_fraction), so the forearm does not drop. Tick thread only; RT-safe.

#include "engine/control/sign_integral.h"
#include "engine/motion/approach_speed.h"
#include "engine/motion/joint_law.h"
#include "engine/motion/motion_config.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

class ElbowLaw final : public JointLaw {
 public:
  void configure(double max_uC, const MotionConfig& config);
  void setLastIntensity(double uC) { last_ = uC; }
  double lastIntensity() const { return last_; }

  double rampTarget() const override { return std::isfinite(learned_) ? learned_ : ownStart(); }
  double rampDuration() const override { return rampTarget() > 0.0 ? rampSeconds_ : 0.0; }
  void activate(double y0, double target) override;
  double step(double measured, double velocity) override;
  double reference() const override { return target_; }
  bool referenceSettled() const override { return true; }
  bool saturated() const override { return law_.saturated(); }
  void applyCharges(double u, MuscleArray& charges) const override;
  void finish(double lastSignal) override {
    last_ = lastSignal;
    learned_ = std::nan("");
  }
  bool learnable() const override { return true; }
  double ownStart() const override { return rampFraction_ * last_; }
  double lowerBound() const override { return law_.lower(); }
  double upperBound() const override { return law_.upper(); }
  void setLearnedStart(double uC) override {
    learned_ = std::isfinite(uC) ? std::clamp(uC, law_.lower(), law_.upper()) : std::nan("");
  }

 private:
  control::SignIntegralLaw law_{0.067, 0.0, 0.0};
  double last_ = 0.0;
  double rampFraction_ = 1.0;  // MotionConfig::elbow_ramp_fraction
  double rampSeconds_ = 1.0;
  ApproachSpeedBound speedBound_;
  double target_ = 0.0;
  double learned_ = std::nan("");
};

}  // namespace reachstim::motion
