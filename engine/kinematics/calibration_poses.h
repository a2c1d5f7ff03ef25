#pragma once
// Where the therapist should put the arm for the kinematic calibration (Klauer et al. 2014, section
// 2.4.1: N >= 9 poses, twelve in their trials). The calibration wizard walks through these in order.

#include <Eigen/Core>

#include <vector>

namespace reachstim {

// The holding limit of the calibration: no pose above this shoulder elevation. Between poses the therapist
// moves the free arm, and a stop there locks brakes that then only brake with their kinetic torque (0.75 of
// static, docs/VIRTUAL_PATIENT.md 3.2). Above about 95 deg the shoulder's load (the spring's residual plus
// the passive tissue) exceeds that torque on S1 and on S3 and S5's worn brakes: with the top poses at 105 deg
// a stop let the arm slide 5.2 / 8.3 / 13.0 deg (S1 / S3 / S5), at 90 deg at most 2.7 deg (docs/SAFETY.md
// "The arm never falls", bench_arm_drop). 15-90 deg still separates l_u, l_f and the camera pose (the
// calibration RMS stays 0.4-1.4 cm, README "Results").
inline constexpr double kCalibrationMaxElevation_deg = 90.0;

// Twelve (theta_u, phi_u, theta_f) poses, rad, inside the default JointLimits and at most
// kCalibrationMaxElevation_deg high, in an order that walks
// the arm upwards. They vary all three joints independently (a straight elbow everywhere could not
// separate l_u from l_f), keep the hands about 15 cm or more apart and stay in front of the user.
// Any non-real-time thread (allocates).
std::vector<Eigen::Vector3d> suggestedCalibrationPoses();

}  // namespace reachstim
