#include "engine/kinematics/calibration_poses.h"

#include "engine/kinematics/joint_limits.h"

#include <array>

namespace reachstim {

std::vector<Eigen::Vector3d> suggestedCalibrationPoses() {
  // Chosen offline (ReachStim's design, not from the paper) from a 15/15/20 deg grid of poses whose
  // elbow, forearm and hand stay 2 cm clear of a box model of the seated user (torso, head, and a table
  // 0.30 m below the shoulder, 0.20 m in front) with the hand in front of the chest: an exchange search
  // maximised det(J^T J) of the calibration Jacobian (l_u 0.30, l_f 0.35, camera 1.3 m in front facing
  // the user) traded against the smallest distance between two hand positions. The two top poses were at
  // 105 deg elevation; they are at kCalibrationMaxElevation_deg now (same rotation and elbow), what the
  // brakes hold when a stop comes while the therapist moves the arm.
  constexpr std::array<std::array<double, 3>, 12> kDegrees{{{15, -45, 15},
                                                            {15, -45, 115},
                                                            {15, 30, 135},
                                                            {30, 30, 75},
                                                            {45, 0, 35},
                                                            {60, -15, 55},
                                                            {60, -45, 15},
                                                            {90, -45, 95},
                                                            {90, -45, 15},
                                                            {90, -15, 35},
                                                            {90, 30, 75},
                                                            {90, 30, 15}}};
  std::vector<Eigen::Vector3d> poses;
  poses.reserve(kDegrees.size());
  for (const auto& [theta_u, phi_u, theta_f] : kDegrees) {
    poses.emplace_back(theta_u * kDegree, phi_u * kDegree, theta_f * kDegree);
  }
  return poses;
}

}  // namespace reachstim
