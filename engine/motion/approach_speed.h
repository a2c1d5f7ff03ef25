#pragma once
// Beyond the paper: an approach speed bound for the sign-integral joints (rotation 2.5.4, elbow 2.5.5).
// The paper's law integrates the charge toward the sign of the error until the joint is within 1 deg, so
// a joint that starts late (the muscle's delay, a charge ramped from below its threshold) arrives fast: on
// the virtual patient the elbow locked at 41 deg/s (median) and the rotation at 28 deg/s, the lock
// anticipation then locked them 1.4-1.8 deg short (median), and the muscle's torque, which decays
// 0.1-0.3 s after the charge goes to 0, slid them on through the weak brakes by anything from 0 to 5 deg.
// With the bound the law integrates away from the target (eases off) while the joint moves toward it
// faster than allowed, and the allowed speed falls with the remaining error. Tick thread only; RT-safe.

#include "engine/motion/motion_config.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

struct ApproachSpeedBound {
  double max_rad_s = 0.0;   // 0 = no bound (the paper's law)
  double approach_s = 0.0;  // the allowed speed is |error| / approach_s, within [min_rad_s, max_rad_s]
  double min_rad_s = 0.0;

  // The error whose sign the integral follows this sample: `error` itself, or its negative while the joint
  // moves toward the target (velocity in rad/s) faster than allowed.
  double drive(double error, double velocity) const {
    if (max_rad_s <= 0.0 || !std::isfinite(velocity) || error == 0.0) {
      return error;
    }
    const double toward = error > 0.0 ? velocity : -velocity;
    const double allowed =
        std::clamp(approach_s > 0.0 ? std::abs(error) / approach_s : max_rad_s, min_rad_s, max_rad_s);
    return toward > allowed ? -error : error;
  }
};

// The bound with MotionConfig's approach constants and the joint's speed limit (0 = none).
inline ApproachSpeedBound approachSpeedBound(double limit_rad_s, const MotionConfig& config) {
  return {limit_rad_s, config.approach_s, config.approach_min_rad_s};
}

}  // namespace reachstim::motion
