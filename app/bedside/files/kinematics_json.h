#pragma once
// The kinematic calibration as JSON: the object `reachstim-cli calibrate` prints, which `fk`/`ik --params`
// and calibration.json's "kinematics" read back. Keys are a contract:
//   l_u, l_f (m), phi_f (rad), euler [phi, theta, psi] (rad, Z-Y-X as in tracker_transform.h),
//   R_k (9 numbers, row-major), t_k [3] (m), rms_m, std_error [9, Theta order], iterations.
// Reading needs l_u, l_f, phi_f, euler and t_k; R_k and the statistics are ignored (euler is the truth).

#include "engine/common/result.h"
#include "engine/kinematics/kinematic_params.h"
#include "engine/kinematics/pose_calibration.h"

#include <QJsonObject>
#include <QString>

namespace reachstim::bedside {

// l_u, l_f, phi_f, euler, R_k, t_k.
QJsonObject kinematicsToJson(const KinematicParams& params);
// The parameters plus rms_m, std_error and iterations: the output of `reachstim-cli calibrate`.
QJsonObject kinematicsToJson(const PoseCalibrationResult& result);

// The error names the missing or bad key; lengths must be positive and plausible in metres (<= 2 m).
Result<KinematicParams> kinematicsFromJson(const QJsonObject& object);
// readJsonObject + kinematicsFromJson; the error names the file.
Result<KinematicParams> readKinematicsFile(const QString& path);

}  // namespace reachstim::bedside
