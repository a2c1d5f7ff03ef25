#pragma once
// Equation (3) of Klauer et al. 2014: p_g = R_k(phi, theta, psi) p_k + t_k maps a point from the
// tracker's (Kinect's) own frame into the global exoskeleton frame.
//
// The paper does not name its Euler convention. ReachStim uses Z-Y-X (yaw, pitch, roll):
//   R_k = Rz(phi) * Ry(theta) * Rx(psi)
// with right-handed elementary rotations (Rz(a) turns +x towards +y). theta is kept in [-90, 90] deg;
// the parameterisation is singular at theta = +-90 deg, i.e. only when the tracker's x axis points
// straight up or down (a camera rolled onto its side), which does not occur in a normal set-up where
// the camera faces the user with its x axis horizontal.

#include <Eigen/Core>

namespace reachstim {

struct TrackerTransform {
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();  // (phi, theta, psi), rad, Z-Y-X as above
  Eigen::Vector3d t_k = Eigen::Vector3d::Zero();    // tracker origin in the global frame, m

  // R_k = Rz(phi) Ry(theta) Rx(psi).
  // Any thread; real-time safe.
  Eigen::Matrix3d rotation() const;
  // Equation (3): tracker frame -> global frame.
  // Any thread; real-time safe.
  Eigen::Vector3d toGlobal(const Eigen::Vector3d& p_k) const;
  // The inverse of equation (3): global frame -> tracker frame.
  // Any thread; real-time safe.
  Eigen::Vector3d toTracker(const Eigen::Vector3d& p_g) const;
};

// The elementary rotations of the convention, and d/dangle of each (for the calibration Jacobian).
// Any thread; real-time safe.
Eigen::Matrix3d rotationX(double angle);
Eigen::Matrix3d rotationY(double angle);
Eigen::Matrix3d rotationZ(double angle);
Eigen::Matrix3d rotationXDerivative(double angle);
Eigen::Matrix3d rotationYDerivative(double angle);
Eigen::Matrix3d rotationZDerivative(double angle);

// The Z-Y-X Euler angles of a rotation matrix (theta in [-90, 90] deg; at theta = +-90 deg psi = 0).
// `rotation` must be orthonormal with determinant +1 (e.g. from Eigen::umeyama).
// Any thread; real-time safe.
TrackerTransform fromRotation(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& t);

}  // namespace reachstim
