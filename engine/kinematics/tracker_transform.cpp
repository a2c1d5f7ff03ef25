#include "engine/kinematics/tracker_transform.h"

#include <cmath>

namespace reachstim {

Eigen::Matrix3d rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Eigen::Matrix3d rotationXDerivative(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 0, 0, 0, 0, -s, -c, 0, c, -s;
  return r;
}

Eigen::Matrix3d rotationYDerivative(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << -s, 0, c, 0, 0, 0, -c, 0, -s;
  return r;
}

Eigen::Matrix3d rotationZDerivative(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << -s, -c, 0, c, -s, 0, 0, 0, 0;
  return r;
}

Eigen::Matrix3d TrackerTransform::rotation() const {
  return rotationZ(euler[0]) * rotationY(euler[1]) * rotationX(euler[2]);
}

Eigen::Vector3d TrackerTransform::toGlobal(const Eigen::Vector3d& p_k) const {
  return rotation() * p_k + t_k;
}

Eigen::Vector3d TrackerTransform::toTracker(const Eigen::Vector3d& p_g) const {
  return rotation().transpose() * (p_g - t_k);
}

TrackerTransform fromRotation(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  // Rz(phi) Ry(theta) Rx(psi) has r(2,0) = -sin(theta), r(1,0)/r(0,0) = tan(phi), r(2,1)/r(2,2) = tan(psi).
  TrackerTransform transform;
  transform.t_k = t;
  const double cosTheta = std::hypot(r(0, 0), r(1, 0));
  const double theta = std::atan2(-r(2, 0), cosTheta);
  if (cosTheta > 1e-9) {
    transform.euler = {std::atan2(r(1, 0), r(0, 0)), theta, std::atan2(r(2, 1), r(2, 2))};
  } else {
    // Gimbal lock: only phi -+ psi is defined; put it all in phi.
    transform.euler = {std::atan2(-r(0, 1), r(1, 1)), theta, 0.0};
  }
  return transform;
}

}  // namespace reachstim
