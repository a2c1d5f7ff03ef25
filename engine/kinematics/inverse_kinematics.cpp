#include "engine/kinematics/inverse_kinematics.h"

#include "engine/common/c_format.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace reachstim {
namespace {

constexpr double kPi = std::numbers::pi;
// A target this close to the workspace boundary counts as reachable (round-off in |p|).
constexpr double kReachTolerance = 1e-9;  // m
// Closer than this to a reach limit, the elbow sits on that limit (see inverseKinematics).
constexpr double kSnapTolerance = 1e-12;  // m

double wrapToPi(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

// Moves a wrapped angle by +-2 pi when that brings it into [lower, upper].
double intoRange(double a, double lower, double upper) {
  for (double shifted : {a, a + 2.0 * kPi, a - 2.0 * kPi}) {
    if (shifted >= lower - kJointLimitTolerance && shifted <= upper + kJointLimitTolerance) {
      return shifted;
    }
  }
  return a;
}

// Distance of a joint vector outside the limits, each joint scaled by its range (0 when inside).
double limitViolation(const Eigen::Vector3d& angles, const JointLimits& limits) {
  const Eigen::Vector3d range = (limits.upper - limits.lower).cwiseMax(1e-12);
  const Eigen::Vector3d below = (limits.lower - angles).cwiseMax(0.0).cwiseQuotient(range);
  const Eigen::Vector3d above = (angles - limits.upper).cwiseMax(0.0).cwiseQuotient(range);
  return (below + above).norm();
}

// Hand distance from the shoulder for an elbow angle: |l_u e_z + l_f R(tf, phi_f) e_z|.
double reachAt(const ArmGeometry& arm, double theta_f) {
  return std::sqrt(
      std::max(0.0, arm.l_u * arm.l_u + arm.l_f * arm.l_f + 2.0 * arm.l_u * arm.l_f * std::cos(theta_f)));
}

struct Candidates {
  std::array<Eigen::Vector3d, 2> angles;
  int count = 0;
};

// The shoulder angles with Rz(pu) Ry(-tu) v = q for |v| = |q|: the z row fixes tu (two roots), then
// the azimuth fixes pu. Points on a rotation axis leave an angle free; it is then set to the value
// inside the limits nearest to 0.
Candidates shoulderSolutions(const Eigen::Vector3d& v, const Eigen::Vector3d& q, double theta_f,
                             const JointLimits& limits) {
  Candidates c;
  const double r = std::hypot(v.x(), v.z());
  const double freeTu = std::clamp(0.0, limits.lower[0], limits.upper[0]);
  std::array<double, 2> tu{freeTu, freeTu};
  int tuCount = 1;
  if (r > 1e-12) {
    const double alpha = std::atan2(v.x(), v.z());
    // cos(tu - alpha) = q_z / r. The sine side comes from q's own components, using |v| = |q|:
    // r^2 - q_z^2 = q_x^2 + q_y^2 - v_y^2, which stays exact next to the vertical axis where acos does not.
    const double sine2 = q.x() * q.x() + q.y() * q.y() - v.y() * v.y();
    if (sine2 < -1e-18) {
      return c;  // q is closer to the z axis than any rotation of v can reach (phi_f != 0)
    }
    const double beta = std::atan2(std::sqrt(std::max(0.0, sine2)), q.z());
    tu = {alpha + beta, alpha - beta};
    tuCount = beta > 1e-12 ? 2 : 1;
  }
  for (int i = 0; i < tuCount; ++i) {
    const Eigen::Vector3d u = rotationR(tu[i], 0.0) * v;  // Ry(-tu) v
    double pu = std::clamp(0.0, limits.lower[1], limits.upper[1]);
    if (std::hypot(u.x(), u.y()) > 1e-12) {
      pu = std::atan2(q.y(), q.x()) - std::atan2(u.y(), u.x());
    }
    c.angles[c.count++] = Eigen::Vector3d(wrapToPi(tu[i]), wrapToPi(pu), theta_f);
  }
  return c;
}

std::string centimetres(double metres) {
  char text[32];
  formatC(text, sizeof text, "%.1f cm", 100.0 * metres);
  return text;
}

std::string degrees(double radians) {
  char text[32];
  formatC(text, sizeof text, "%.1f", radians / kDegree);
  return text;
}

std::string metres(double m) {
  char text[32];
  formatC(text, sizeof text, "%.3f m", m);
  return text;
}

// Names the joints a candidate needs outside their limits, e.g. "phi_u -95.0 deg (limits -60.0..90.0)".
std::string violatedJoints(const Eigen::Vector3d& angles, const JointLimits& limits) {
  static const char* const names[3] = {"theta_u", "phi_u", "theta_f"};
  std::string text;
  for (int j = 0; j < 3; ++j) {
    if (angles[j] < limits.lower[j] - kJointLimitTolerance ||
        angles[j] > limits.upper[j] + kJointLimitTolerance) {
      text += (text.empty() ? "" : ", ") + std::string(names[j]) + " " + degrees(angles[j]) +
              " deg (limits " + degrees(limits.lower[j]) + ".." + degrees(limits.upper[j]) + ")";
    }
  }
  return text;
}

}  // namespace

Eigen::Vector3d closestReachableAngles(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                       const JointLimits& limits) {
  // Coarse grid for the start, so that the local search begins in the right basin.
  constexpr int kGrid = 7;
  Eigen::Vector3d best = limits.center();
  double bestDistance = (forwardKinematics(arm, best) - target).norm();
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      for (int k = 0; k < kGrid; ++k) {
        const Eigen::Vector3d s(i, j, k);
        const Eigen::Vector3d angles =
            limits.lower + (limits.upper - limits.lower).cwiseProduct(s / (kGrid - 1));
        const double distance = (forwardKinematics(arm, angles) - target).norm();
        if (distance < bestDistance) {
          best = angles;
          bestDistance = distance;
        }
      }
    }
  }
  // Levenberg-style damping keeps the projected step well-posed at singular poses (straight elbow).
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 100 && lambda < 1e6; ++iteration) {
    const Eigen::Matrix3d j = forwardKinematicsJacobian(arm, best);
    const Eigen::Vector3d error = target - forwardKinematics(arm, best);
    const Eigen::Matrix3d h = j.transpose() * j + lambda * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d step = h.ldlt().solve(j.transpose() * error);
    const Eigen::Vector3d trial = limits.clamp(best + step);
    const double distance = (forwardKinematics(arm, trial) - target).norm();
    if (distance < bestDistance - 1e-15) {
      const bool converged = bestDistance - distance < 1e-13;
      best = trial;
      bestDistance = distance;
      lambda = std::max(lambda * 0.3, 1e-9);
      if (converged) {
        break;
      }
    } else {
      lambda *= 10.0;
    }
  }
  return best;
}

Result<Eigen::Vector3d> inverseKinematics(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                          const JointLimits& limits) {
  return inverseKinematicsNearest(arm, target, limits.center(), limits);
}

IkSolution solveInverseKinematics(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                  const Eigen::Vector3d& preferred, const JointLimits& limits) {
  IkSolution out;
  if (!target.allFinite() || !preferred.allFinite()) {
    out.failure = IkFailure::NotFinite;
    return out;
  }
  if (!(arm.l_u > 0.0) || !(arm.l_f > 0.0) || !std::isfinite(arm.l_u) || !std::isfinite(arm.l_f) ||
      !std::isfinite(arm.phi_f)) {
    out.failure = IkFailure::BadArm;
    return out;
  }
  if (!limits.lower.allFinite() || !limits.upper.allFinite() ||
      !(limits.lower.array() <= limits.upper.array()).all()) {
    out.failure = IkFailure::BadLimits;
    return out;
  }
  // theta_f lives in [0, pi] (paper section 2.4) intersected with the elbow limits; reach shrinks as
  // the elbow flexes, so the limits bound |p| to [reachAt(tf_max), reachAt(tf_min)].
  const double tfLow = std::max(0.0, limits.lower[2]);
  const double tfHigh = std::min(kPi, limits.upper[2]);
  if (tfLow > tfHigh) {
    out.failure = IkFailure::ElbowLimits;
    return out;
  }
  const double d = target.norm();
  out.distance_m = d;
  out.reach_max_m = reachAt(arm, tfLow);
  out.reach_min_m = reachAt(arm, tfHigh);
  out.elbow_max_rad = tfHigh;
  if (d > out.reach_max_m + kReachTolerance || d < out.reach_min_m - kReachTolerance) {
    const bool tooFar = d > out.reach_max_m;
    const double radialGap = tooFar ? d - out.reach_max_m : out.reach_min_m - d;
    const double nearest =
        (forwardKinematics(arm, closestReachableAngles(arm, target, limits)) - target).norm();
    out.failure = tooFar ? IkFailure::TooFar : IkFailure::TooClose;
    out.outside_m = std::max(radialGap, nearest);
    return out;
  }
  // Law of cosines in half-angle form (exact to round-off away from the ends). At a straight elbow |p|
  // carries no first-order information about theta_f, so targets within round-off of a reach limit snap
  // to that limit instead of turning a 1e-16 error in |p| into a 1e-8 rad error in theta_f.
  double theta_f = 0.0;
  if (std::abs(d - out.reach_max_m) <= kSnapTolerance) {
    theta_f = tfLow;
  } else if (std::abs(d - out.reach_min_m) <= kSnapTolerance) {
    theta_f = tfHigh;
  } else {
    const double sum = arm.l_u + arm.l_f, difference = std::abs(arm.l_u - arm.l_f);
    theta_f = 2.0 * std::atan2(std::sqrt(std::max(0.0, (sum - d) * (sum + d))),
                               std::sqrt(std::max(0.0, (d - difference) * (d + difference))));
    theta_f = std::clamp(theta_f, tfLow, tfHigh);
  }

  const Candidates candidates = shoulderSolutions(localArmVector(arm, theta_f), -target, theta_f, limits);
  out.candidates = candidates.count;
  int chosen = -1;
  double chosenScore = 0.0;
  Eigen::Vector3d chosenAngles = Eigen::Vector3d::Zero();
  double leastViolation = 1e300;
  for (int i = 0; i < candidates.count; ++i) {
    Eigen::Vector3d a = candidates.angles[i];
    for (int j = 0; j < 3; ++j) {
      a[j] = intoRange(a[j], limits.lower[j], limits.upper[j]);
    }
    const double violation = limitViolation(a, limits);
    if (violation < leastViolation) {
      leastViolation = violation;
      out.least_violating = a;
    }
    if (!limits.contains(a)) {
      continue;
    }
    // Of two admissible solutions take the one nearer the preferred angles (each joint scaled by its range).
    const Eigen::Vector3d range = (limits.upper - limits.lower).cwiseMax(1e-12);
    const double score = (a - preferred).cwiseQuotient(range).squaredNorm();
    if (chosen < 0 || score < chosenScore) {
      chosen = i;
      chosenScore = score;
      chosenAngles = limits.clamp(a);
    }
  }
  if (chosen >= 0 && (forwardKinematics(arm, chosenAngles) - target).norm() < 1e-6) {
    out.ok = true;
    out.angles = chosenAngles;
    return out;
  }
  out.failure = IkFailure::JointRange;
  out.outside_m = (forwardKinematics(arm, closestReachableAngles(arm, target, limits)) - target).norm();
  return out;
}

Result<Eigen::Vector3d> inverseKinematicsNearest(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                                 const Eigen::Vector3d& preferred,
                                                 const JointLimits& limits) {
  const IkSolution s = solveInverseKinematics(arm, target, preferred, limits);
  switch (s.failure) {
    case IkFailure::None:
      return s.angles;
    case IkFailure::NotFinite:
      return Error{"inverse kinematics: the target (or the preferred angles) is not finite"};
    case IkFailure::BadArm:
      return Error{"inverse kinematics: the arm lengths must be positive and finite"};
    case IkFailure::BadLimits:
      return Error{"inverse kinematics: joint limits must be finite with lower <= upper"};
    case IkFailure::ElbowLimits:
      return Error{"inverse kinematics: the elbow limits exclude the whole range [0, 180] deg"};
    case IkFailure::TooFar:
      return Error{"target is " + centimetres(s.outside_m) +
                   " outside the workspace: too far from the shoulder (" + metres(s.distance_m) +
                   ", the arm reaches at most " + metres(s.reach_max_m) + ")"};
    case IkFailure::TooClose:
      return Error{"target is " + centimetres(s.outside_m) +
                   " outside the workspace: too close to the shoulder (" + metres(s.distance_m) +
                   ", the elbow limit of " + degrees(s.elbow_max_rad) + " deg keeps the hand at least " +
                   metres(s.reach_min_m) + " away)"};
    case IkFailure::JointRange: {
      std::string why = "outside the joint range";
      if (s.candidates == 0) {
        why += " (no shoulder rotation reaches it with phi_f = " + degrees(arm.phi_f) + " deg)";
      } else {
        why += " (it would need " + violatedJoints(s.least_violating, limits) + ")";
      }
      return Error{"target is " + centimetres(s.outside_m) + " outside the workspace: " + why};
    }
  }
  return Error{"inverse kinematics failed"};
}

}  // namespace reachstim
