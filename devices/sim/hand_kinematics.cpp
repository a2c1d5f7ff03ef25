#include "devices/sim/hand_kinematics.h"

#include <Eigen/Geometry>

#include <cmath>

namespace reachstim::sim {

Eigen::Matrix3d armRotation(double theta, double phi) {
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  Eigen::Matrix3d r;
  r << cp * ct, -sp, -st * cp,  //
      ct * sp, cp, -sp * st,    //
      st, 0.0, ct;
  return r;
}

Eigen::Vector3d rigidHandPosition(const JointArray& q, double upper_m, double fore_m, double phi_f) {
  const Eigen::Matrix3d ru =
      armRotation(q[index(Joint::ShoulderElevation)], q[index(Joint::ShoulderRotation)]);
  const Eigen::Matrix3d rf = armRotation(q[index(Joint::Elbow)], phi_f);
  return -(upper_m * ru + fore_m * ru * rf) * Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d deflectedHandPosition(const SubjectParams& s, const ArmInertia& inertia, const JointArray& q,
                                      const JointArray& muscle_Nm, double weight_share) {
  // The straps and shells give under the person's own arm weight and the muscles' pull (the encoders
  // sit on the rigid exoskeleton and do not see it; paper section 4 on the rigid-body assumption).
  JointArray load = gravityTorque(inertia.upper_human, inertia.fore_human, s, q);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    load[j] = weight_share * load[j] + muscle_Nm[j];
  }
  JointArray actual = q;
  actual[index(Joint::ShoulderElevation)] +=
      s.deflection.shoulder_sag_rad_per_Nm * load[index(Joint::ShoulderElevation)];
  actual[index(Joint::Elbow)] += s.deflection.elbow_sag_rad_per_Nm * load[index(Joint::Elbow)];
  // The soft tissue's play: the load pushes the arm to its side of the shell (VIRTUAL_PATIENT.md 4.2).
  for (std::size_t j = 0; j < kJointCount; ++j) {
    actual[j] += s.deflection.play_rad[j] * std::tanh(load[j] / s.deflection.play_onset_Nm);
  }
  // The forearm's weight twists the upper-arm shell about the humerus, turning the "fixed" humeral
  // rotation phi_f: torque = a . (c_f d x F_g), a the upper-arm direction, d the forearm direction.
  const Eigen::Matrix3d ru =
      armRotation(actual[index(Joint::ShoulderElevation)], actual[index(Joint::ShoulderRotation)]);
  const Eigen::Vector3d a = -ru.col(2);
  const Eigen::Vector3d d = -(ru * armRotation(actual[index(Joint::Elbow)], s.humeral_rotation_rad)).col(2);
  const Eigen::Vector3d weight(0.0, 0.0, -9.81 * inertia.fore.mass_kg);
  const double twist_torque = weight_share * a.dot((inertia.fore.com_m * d).cross(weight));
  const double phi_f = s.humeral_rotation_rad - s.deflection.humeral_twist_rad_per_Nm * twist_torque;
  // The anatomical shoulder centre rises as the arm elevates; the exoskeleton's linear guide lets it
  // (paper 2.2: misalignment of the anatomical and mechanical shoulder joint).
  const double elevation = q[index(Joint::ShoulderElevation)];
  const Eigen::Vector3d rise(0.0, 0.0, s.deflection.shoulder_rise_m * (1.0 - std::cos(elevation)));
  const Eigen::Vector3d rigid = rigidHandPosition(actual, s.upper_arm_length_m, s.forearm_length_m, phi_f);
  // The paralysed hand hangs at the wrist: the marker beyond it turns towards gravity by an angle
  // growing with the gravity component across the forearm (a compliant wrist, [A]).
  const Eigen::Vector3d fore_dir = -(ru * armRotation(actual[index(Joint::Elbow)], phi_f)).col(2);
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  const Eigen::Vector3d across = down - down.dot(fore_dir) * fore_dir;
  Eigen::Vector3d droop = Eigen::Vector3d::Zero();
  if (across.norm() > 1e-9) {
    const double angle = s.deflection.wrist_droop_rad * across.norm();
    const double r = s.deflection.marker_from_wrist_m;
    droop = r * ((std::cos(angle) - 1.0) * fore_dir + std::sin(angle) * across.normalized());
  }
  return rise + rigid + droop;
}

}  // namespace reachstim::sim
