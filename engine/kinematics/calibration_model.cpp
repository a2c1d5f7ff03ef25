#include "engine/kinematics/calibration_model.h"

namespace reachstim {

KinematicTheta toTheta(const KinematicParams& p) {
  KinematicTheta theta;
  theta << p.arm.l_u, p.arm.l_f, p.arm.phi_f, p.tracker.euler, p.tracker.t_k;
  return theta;
}

KinematicParams fromTheta(const KinematicTheta& theta) {
  KinematicParams p;
  p.arm = {theta[0], theta[1], theta[2]};
  p.tracker.euler = theta.segment<3>(3);
  p.tracker.t_k = theta.segment<3>(6);
  return p;
}

Eigen::VectorXd calibrationResiduals(const KinematicParams& params,
                                     const std::vector<CalibrationPose>& poses) {
  Eigen::VectorXd e(3 * static_cast<Eigen::Index>(poses.size()));
  for (size_t i = 0; i < poses.size(); ++i) {
    e.segment<3>(3 * static_cast<Eigen::Index>(i)) =
        forwardKinematics(params.arm, poses[i].angles) - params.tracker.toGlobal(poses[i].hand_k);
  }
  return e;
}

Eigen::MatrixXd calibrationJacobian(const KinematicParams& params,
                                    const std::vector<CalibrationPose>& poses) {
  const auto& arm = params.arm;
  const Eigen::Vector3d& euler = params.tracker.euler;
  const Eigen::Matrix3d rz = rotationZ(euler[0]), ry = rotationY(euler[1]), rx = rotationX(euler[2]);
  const Eigen::Matrix3d dRdPhi = rotationZDerivative(euler[0]) * ry * rx;
  const Eigen::Matrix3d dRdTheta = rz * rotationYDerivative(euler[1]) * rx;
  const Eigen::Matrix3d dRdPsi = rz * ry * rotationXDerivative(euler[2]);

  Eigen::MatrixXd j(3 * static_cast<Eigen::Index>(poses.size()), kKinematicParamCount);
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d& a = poses[i].angles;
    const Eigen::Matrix3d shoulder = rotationR(a[0], a[1]);
    auto rows = j.middleRows<3>(3 * static_cast<Eigen::Index>(i));
    // Equation (1) is linear in l_u and l_f; phi_f enters only through R(theta_f, phi_f).
    rows.col(0) = -shoulder.col(2);
    rows.col(1) = -shoulder * rotationR(a[2], arm.phi_f).col(2);
    rows.col(2) = -arm.l_f * shoulder * rotationRdPhi(a[2], arm.phi_f).col(2);
    // The tracker part enters with a minus sign: e = p_FK - (R_k p_k + t_k).
    rows.col(3) = -dRdPhi * poses[i].hand_k;
    rows.col(4) = -dRdTheta * poses[i].hand_k;
    rows.col(5) = -dRdPsi * poses[i].hand_k;
    rows.rightCols<3>() = -Eigen::Matrix3d::Identity();
  }
  return j;
}

}  // namespace reachstim
