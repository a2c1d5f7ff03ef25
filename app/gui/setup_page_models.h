#pragma once
// The set-up activities' status turned into what the wizard pages show (widgets/wizard/setup_models.h):
// unit conversion (rad -> deg), the nominal hand positions of the suggested poses for the coverage view,
// the identified model's simulated step response. Pure functions, GUI thread (they allocate).

#include "app/bedside/activity_status.h"
#include "engine/kinematics/calibration_model.h"
#include "engine/setup/step_response_procedure.h"
#include "widgets/wizard/setup_models.h"

#include <Eigen/Core>

#include <vector>

namespace reachstim::gui {

wizard::Hands toHands(bedside::HandsState state);
wizard::ThresholdModel thresholdModel(const bedside::ActivityStatus& status, double searchLimit_uC);
wizard::PlacementModel placementModel(const bedside::ActivityStatus& status);
wizard::TeachInModel teachInModel(const bedside::ActivityStatus& status);
// One row per suggested pose: its angles, its state, where the hand is with the nominal geometry.
QVector<wizard::PoseRow> poseRows(const bedside::PoseStatus& poses,
                                  const std::vector<Eigen::Vector3d>& suggested);
// The poses recorded so far, in order (what PoseCalibrationProcedure::fit() would use).
std::vector<CalibrationPose> recordedPoses(const bedside::PoseStatus& poses);
// The recording, the model's noise-free response from the same operating point, the fit and the poles.
void showIdentification(wizard::ShoulderModel& model, const std::vector<double>& charges_uC,
                        const std::vector<double>& angles_rad,
                        const setup::ShoulderIdentification* identified);

}  // namespace reachstim::gui
