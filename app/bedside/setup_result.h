#pragma once
// Everything the set-up session produces (paper section 2.6: stimulation parameters, kinematic model
// and coordinate transformation, shoulder controller, taught rest and mouth poses). Written to
// calibration.json and read back with --calibration so a session can start from an earlier set-up.

#include "engine/common/stimulation_calibration.h"
#include "engine/kinematics/pose_calibration.h"
#include "engine/setup/step_response_procedure.h"

#include <vector>

namespace reachstim::bedside {

struct SetupResult {
  StimulationCalibration stimulation{};
  PoseCalibrationResult kinematics;
  std::vector<CalibrationPose> poses;  // as recorded (poses.csv)
  std::vector<double> step_charges;    // step_response.csv
  std::vector<double> step_angles;
  setup::ShoulderIdentification shoulder;
  JointArray rest{};  // taught poses, rad
  JointArray mouth{};
  double duration_s = 0.0;  // simulated bedside time the set-up took
};

}  // namespace reachstim::bedside
