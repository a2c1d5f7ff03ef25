#pragma once
// The exoskeleton/arm forward kinematics of Klauer et al. 2014, section 2.4, equations (1) and (2).
// Global (exoskeleton) frame: origin in the shoulder joint, x forward, z up (the arm hangs along -z
// at zero angles, theta_u = 90 deg points the upper arm forward along +x).

#include <Eigen/Core>

namespace reachstim {

// The three kinematic parameters the paper calibrates per user (section 2.4.1).
struct ArmGeometry {
  double l_u = 0.30;   // upper arm length (shoulder to elbow), m
  double l_f = 0.35;   // forearm length (elbow to hand), m
  double phi_f = 0.0;  // fixed humeral rotation of the exoskeleton's forearm link, rad
};

// Equation (2): R(theta, phi) = Rz(phi) * Ry(-theta).
// Any thread; real-time safe.
Eigen::Matrix3d rotationR(double theta, double phi);

// d R(theta, phi) / d phi, used by the calibration Jacobian and the inverse kinematics.
// Any thread; real-time safe.
Eigen::Matrix3d rotationRdPhi(double theta, double phi);

// d R(theta, phi) / d theta.
// Any thread; real-time safe.
Eigen::Matrix3d rotationRdTheta(double theta, double phi);

// The hand position in the upper arm's frame before the shoulder rotation:
// l_u e_z + l_f R(theta_f, phi_f) e_z, so that p = -R(theta_u, phi_u) * localArmVector(...).
// Any thread; real-time safe.
Eigen::Vector3d localArmVector(const ArmGeometry& arm, double theta_f);

// Equation (1): p = -(l_u R(tu, pu) + l_f R(tu, pu) R(tf, phi_f)) e_z, in the global frame (m).
// angles = (theta_u, phi_u, theta_f) in rad.
// Any thread; real-time safe.
Eigen::Vector3d forwardKinematics(const ArmGeometry& arm, const Eigen::Vector3d& angles);

// d p / d (theta_u, phi_u, theta_f): column j is the hand velocity per unit rate of joint j (m/rad).
// Any thread; real-time safe.
Eigen::Matrix3d forwardKinematicsJacobian(const ArmGeometry& arm, const Eigen::Vector3d& angles);

}  // namespace reachstim
