#pragma once
// Where the therapist should put the arm for the kinematic calibration (Klauer et al. 2014, section
// 2.4.1: N >= 9 poses, twelve in their trials). The calibration wizard walks through these in order.

#include <Eigen/Core>

#include <vector>

namespace reachstim {

// Twelve (theta_u, phi_u, theta_f) poses, rad, inside the default JointLimits, in an order that walks
// the arm upwards. They vary all three joints independently (a straight elbow everywhere could not
// separate l_u from l_f), keep the hands about 15 cm or more apart and stay in front of the user.
// Any non-real-time thread (allocates).
std::vector<Eigen::Vector3d> suggestedCalibrationPoses();

}  // namespace reachstim
