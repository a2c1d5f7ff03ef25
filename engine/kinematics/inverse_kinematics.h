#pragma once
// Inverse of equation (1) of Klauer et al. 2014: the joint angles that put the hand at a global target.
// The paper solves equation (1) numerically and notes the solution is unique because phi_f is fixed and
// theta_f is limited to [0, pi] (section 2.4); here it is solved in closed form.

#include "engine/common/result.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/joint_limits.h"

#include <Eigen/Core>

namespace reachstim {

// (theta_u, phi_u, theta_f) with theta_f in [0, pi] and all three inside `limits`, or an Error saying
// how far (cm) the target lies outside the reachable workspace and why (too far / too close / outside
// joint range). theta_f follows from |p| by the law of cosines; the shoulder angles then rotate the
// local arm vector onto -p, and of the (at most two) shoulder solutions the one inside the limits wins.
// With phi_f != 0 and a strongly flexed elbow both can lie inside the limits; then the one nearer the
// middle of the ranges is returned.
// Any thread; real-time safe for reachable targets (only an error message allocates).
Result<Eigen::Vector3d> inverseKinematics(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                          const JointLimits& limits = {});

// As inverseKinematics, but of two admissible solutions the one nearer `preferred` (e.g. the current
// angles, so that the controller does not swing the arm over to the other branch).
// Any thread; real-time safe for reachable targets (only an error message allocates).
Result<Eigen::Vector3d> inverseKinematicsNearest(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                                 const Eigen::Vector3d& preferred,
                                                 const JointLimits& limits = {});

// What inverseKinematicsNearest found, without words: the real-time tick uses this (no message is built,
// nothing allocates); the Result form above turns a failure into its one-line explanation.
enum class IkFailure { None, NotFinite, BadArm, BadLimits, ElbowLimits, TooFar, TooClose, JointRange };
struct IkSolution {
  bool ok = false;
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  IkFailure failure = IkFailure::None;
  double outside_m = 0.0;  // how far the target lies outside what the arm can reach
  double distance_m = 0.0, reach_max_m = 0.0, reach_min_m = 0.0, elbow_max_rad = 0.0;
  int candidates = 0;  // shoulder solutions before the joint limits
  Eigen::Vector3d least_violating = Eigen::Vector3d::Zero();
};
// Any thread; real-time safe (no allocation, also on failure).
IkSolution solveInverseKinematics(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                  const Eigen::Vector3d& preferred, const JointLimits& limits = {});

// The angles inside `limits` whose hand position is nearest to `target` (damped Gauss-Newton projected
// on the limits, started from the best point of a coarse grid, so it is a local search). The controller
// can use it to move as close as possible to an unreachable object.
// Any thread; real-time safe (no allocation).
Eigen::Vector3d closestReachableAngles(const ArmGeometry& arm, const Eigen::Vector3d& target,
                                       const JointLimits& limits = {});

}  // namespace reachstim
