#pragma once
// The least-squares model of the kinematic calibration (Klauer et al. 2014, equations (5) and (6)):
// per pose i the residual e_i = p_FK(angles_i; l_u, l_f, phi_f) - (R_k(phi, theta, psi) p_k,i + t_k),
// and its analytic Jacobian with respect to Theta = [l_u l_f phi_f phi theta psi t_k^T]^T.

#include "engine/kinematics/kinematic_params.h"

#include <Eigen/Core>

#include <vector>

namespace reachstim {

// One calibration pose: the exoskeleton angles and the hand as the tracker saw it (equation (4)).
struct CalibrationPose {
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();  // theta_u, phi_u, theta_f, rad
  Eigen::Vector3d hand_k = Eigen::Vector3d::Zero();  // hand in the tracker frame, m
};

inline constexpr int kKinematicParamCount = 9;
using KinematicTheta = Eigen::Matrix<double, kKinematicParamCount, 1>;

// Theta in the paper's order [l_u l_f phi_f phi theta psi t_x t_y t_z].
// Any thread; real-time safe.
KinematicTheta toTheta(const KinematicParams& params);
// Any thread; real-time safe.
KinematicParams fromTheta(const KinematicTheta& theta);

// The stacked residuals e_1..e_N of equation (6) (3N entries, m).
// Any non-real-time thread (allocates).
Eigen::VectorXd calibrationResiduals(const KinematicParams& params,
                                     const std::vector<CalibrationPose>& poses);

// d e / d Theta (3N x 9), analytic.
// Any non-real-time thread (allocates).
Eigen::MatrixXd calibrationJacobian(const KinematicParams& params, const std::vector<CalibrationPose>& poses);

}  // namespace reachstim
