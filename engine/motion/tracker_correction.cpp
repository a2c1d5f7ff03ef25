#include "engine/motion/tracker_correction.h"

#include "engine/kinematics/inverse_kinematics.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace reachstim::motion {

namespace {
Eigen::Vector3d vec(const JointArray& a) {
  return {a[0], a[1], a[2]};
}
}  // namespace

const char* name(TrackerCheck check) {
  switch (check) {
    case TrackerCheck::Gathering:
      return "gathering";
    case TrackerCheck::Within:
      return "within";
    case TrackerCheck::Correct:
      return "correct";
    case TrackerCheck::TrackerLost:
      return "tracker lost";
    case TrackerCheck::LimitReached:
      return "limit reached";
    case TrackerCheck::BelowTolerance:
      return "below the joints' tolerance";
    case TrackerCheck::Refused:
      return "outside the workspace or the limits";
  }
  return "unknown";
}

void TrackerCorrection::configure(const TrackerCorrectionConfig& config, const ArmGeometry& arm,
                                  const JointLimits& limits, const TrackerTransform& tracker,
                                  double tolerance_rad) {
  config_ = config;
  arm_ = arm;
  limits_ = limits;
  tracker_ = tracker;
  tolerance_rad_ = tolerance_rad;
}

void TrackerCorrection::beginMovement(const Eigen::Vector3d& target_g) {
  target_g_ = target_g;
  made_ = 0;
  error_m_ = 0.0;
  shift_m_ = 0.0;
}

void TrackerCorrection::beginCheck(double now_s) {
  checkStart_s_ = now_s;
  gathered_ = 0;
  trackerSum_.setZero();
  exoSum_.setZero();
}

TrackerCheck TrackerCorrection::check(double now_s, const TrackerSample& sample, const JointArray& measured) {
  // Only what the camera saw after the joints were placed, each frame once, and none that is old.
  const bool fresh = sample.valid && sample.hand_k.allFinite() && sample.time_s >= checkStart_s_ &&
                     sample.time_s > lastSample_s_ && now_s - sample.time_s <= config_.stale_s;
  if (fresh) {
    lastSample_s_ = sample.time_s;
    trackerSum_ += tracker_.toGlobal(sample.hand_k);
    exoSum_ += forwardKinematics(arm_, vec(measured));
    ++gathered_;
  }
  if (gathered_ >= std::max(1, config_.samples)) {
    return decide(measured);
  }
  return now_s - checkStart_s_ >= config_.gather_s ? TrackerCheck::TrackerLost : TrackerCheck::Gathering;
}

bool TrackerCorrection::fewestJoints(const Eigen::Vector3d& q, const Eigen::Vector3d& exo,
                                     const Eigen::Vector3d& error, const Eigen::Vector3d& shift,
                                     Eigen::Vector3d& out) const {
  static_assert(index(Joint::ShoulderRotation) == 1 && index(Joint::Elbow) == 2, "subsets in joint order");
  // Cheapest first (see the header): the elbow, the rotation, both.
  constexpr std::array<std::array<bool, kJointCount>, 3> kSubsets{
      {{false, false, true}, {false, true, false}, {false, true, true}}};
  const Eigen::Vector3d hand = forwardKinematics(arm_, q);
  const Eigen::Matrix3d jacobian = forwardKinematicsJacobian(arm_, q);
  for (const auto& moves : kSubsets) {
    Eigen::Matrix3d j = jacobian;
    for (int c = 0; c < 3; ++c) {
      if (!moves[static_cast<std::size_t>(c)]) {
        j.col(c).setZero();
      }
    }
    // Least squares over the moving joints by the normal equations (a fixed-size LDLT allocates nothing);
    // a held joint's row reads 1 * step = 0.
    Eigen::Matrix3d normal = j.transpose() * j;
    for (int c = 0; c < 3; ++c) {
      if (!moves[static_cast<std::size_t>(c)]) {
        normal(c, c) = 1.0;
      }
    }
    const Eigen::Vector3d step = normal.ldlt().solve(j.transpose() * shift);
    const Eigen::Vector3d candidate = q + step;
    const Eigen::Vector3d moved = forwardKinematics(arm_, candidate) - hand;
    if (step.allFinite() && limits_.contains(candidate, 0.0) &&
        (error - moved).norm() <= config_.threshold_m) {
      out = candidate;
      return true;
    }
  }
  // All three: the inverse kinematics of the shifted aim.
  const IkSolution ik = solveInverseKinematics(arm_, exo + shift, q, limits_);
  out = ik.angles;
  return ik.ok;
}

TrackerCheck TrackerCorrection::decide(const JointArray& measured) {
  const Eigen::Vector3d hand = trackerSum_ / gathered_;
  const Eigen::Vector3d exo = exoSum_ / gathered_;
  const Eigen::Vector3d error = target_g_ - hand;
  error_m_ = error.norm();
  shift_m_ = 0.0;
  if (error_m_ <= config_.threshold_m) {
    return TrackerCheck::Within;
  }
  if (made_ >= config_.max_corrections) {
    return TrackerCheck::LimitReached;
  }
  // The hand moves with the exoskeleton: to move it toward the target, move the exoskeleton's hand by as
  // much, up to aim_m from the target and at most max_step_m.
  shift_m_ = std::min(error_m_ - config_.aim_m, config_.max_step_m);
  const Eigen::Vector3d shift = error * (shift_m_ / error_m_);
  if ((exo + shift - target_g_).norm() > config_.max_offset_m) {
    return TrackerCheck::Refused;
  }
  const Eigen::Vector3d q = vec(measured);
  Eigen::Vector3d angles;
  if (!fewestJoints(q, exo, error, shift, angles)) {
    return TrackerCheck::Refused;
  }
  if ((angles - q).cwiseAbs().maxCoeff() < tolerance_rad_) {
    return TrackerCheck::BelowTolerance;
  }
  corrected_ = {angles[0], angles[1], angles[2]};
  ++made_;
  return TrackerCheck::Correct;
}

}  // namespace reachstim::motion
