#pragma once
// The exoskeleton's joint ranges, shared by the inverse kinematics, the calibration pose suggestions and
// the controller. The paper gives only theta_f in [0, pi] (section 2.4); the defaults below are
// conservative ranges for a passive shoulder/elbow exoskeleton with the arm resting on a table
// (ReachStim's choice, not from the paper):
//   theta_u (shoulder elevation)          [0, 120] deg: hanging down .. above shoulder height
//   phi_u   (shoulder horizontal rotation) [-60, 90] deg: outward .. inward across the body
//   theta_f (elbow flexion)               [0, 150] deg: straight .. hand near the shoulder/mouth

#include <Eigen/Core>

#include <numbers>

namespace reachstim {

inline constexpr double kDegree = std::numbers::pi / 180.0;
// Angles this close outside a limit still count as inside (round-off, e.g. -1e-17 for 0).
inline constexpr double kJointLimitTolerance = 1e-9;  // rad

struct JointLimits {
  Eigen::Vector3d lower{0.0 * kDegree, -60.0 * kDegree, 0.0 * kDegree};  // theta_u, phi_u, theta_f
  Eigen::Vector3d upper{120.0 * kDegree, 90.0 * kDegree, 150.0 * kDegree};

  // Any thread; real-time safe.
  bool contains(const Eigen::Vector3d& angles, double tolerance = kJointLimitTolerance) const {
    return ((angles - lower).array() >= -tolerance).all() && ((upper - angles).array() >= -tolerance).all();
  }
  // Any thread; real-time safe.
  Eigen::Vector3d clamp(const Eigen::Vector3d& angles) const {
    return angles.cwiseMax(lower).cwiseMin(upper);
  }
  // Any thread; real-time safe.
  Eigen::Vector3d center() const { return 0.5 * (lower + upper); }
};

}  // namespace reachstim
