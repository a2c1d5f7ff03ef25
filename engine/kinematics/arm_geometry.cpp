#include "engine/kinematics/arm_geometry.h"

#include <cmath>

namespace reachstim {

Eigen::Matrix3d rotationR(double theta, double phi) {
  // Klauer et al. 2014, equation (2), written out entry by entry.
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d r;
  r << cp * ct, -sp, -st * cp,  //
      ct * sp, cp, -sp * st,    //
      st, 0.0, ct;
  return r;
}

Eigen::Matrix3d rotationRdPhi(double theta, double phi) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d d;
  d << -sp * ct, -cp, st * sp,  //
      ct * cp, -sp, -cp * st,   //
      0.0, 0.0, 0.0;
  return d;
}

Eigen::Matrix3d rotationRdTheta(double theta, double phi) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d d;
  d << -cp * st, 0.0, -ct * cp,  //
      -st * sp, 0.0, -sp * ct,   //
      ct, 0.0, -st;
  return d;
}

Eigen::Vector3d localArmVector(const ArmGeometry& arm, double theta_f) {
  return arm.l_u * Eigen::Vector3d::UnitZ() + arm.l_f * rotationR(theta_f, arm.phi_f).col(2);
}

Eigen::Vector3d forwardKinematics(const ArmGeometry& arm, const Eigen::Vector3d& angles) {
  return -rotationR(angles[0], angles[1]) * localArmVector(arm, angles[2]);
}

Eigen::Matrix3d forwardKinematicsJacobian(const ArmGeometry& arm, const Eigen::Vector3d& angles) {
  const Eigen::Vector3d v = localArmVector(arm, angles[2]);
  Eigen::Matrix3d j;
  j.col(0) = -rotationRdTheta(angles[0], angles[1]) * v;
  j.col(1) = -rotationRdPhi(angles[0], angles[1]) * v;
  j.col(2) = -rotationR(angles[0], angles[1]) * (arm.l_f * rotationRdTheta(angles[2], arm.phi_f).col(2));
  return j;
}

}  // namespace reachstim
