#include "app/gui/setup_page_models.h"

#include "engine/identification/arx_model.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/pose_calibration.h"
#include "engine/setup/holding_check.h"
#include "engine/setup/pose_calibration_procedure.h"
#include "engine/setup/threshold_procedure.h"

#include <cmath>

namespace reachstim::gui {

namespace {
constexpr double kToDeg = 180.0 / M_PI;
}  // namespace

wizard::Hands toHands(bedside::HandsState state) {
  switch (state) {
    case bedside::HandsState::Off:
      return wizard::Hands::Off;
    case bedside::HandsState::Guiding:
      return wizard::Hands::Guiding;
    case bedside::HandsState::Holding:
      return wizard::Hands::Holding;
    case bedside::HandsState::Locking:
      return wizard::Hands::Locking;
  }
  return wizard::Hands::Off;
}

wizard::ThresholdModel thresholdModel(const bedside::ActivityStatus& status, double searchLimit_uC) {
  const bedside::ThresholdStatus& t = status.thresholds;
  wizard::ThresholdModel model;
  model.onsetFound = t.threshold_found;
  model.maximumFound = t.maximum_found;
  model.brakeLimited = t.brake_limited;
  model.values = t.found;
  model.rampingMuscle =
      t.state == static_cast<int>(setup::ThresholdProcedure::State::Ramping) ? t.muscle : -1;
  model.charge_uC = t.charge_uC;
  model.searchLimit_uC = searchLimit_uC;
  model.moved_deg = t.moved_rad * kToDeg;
  model.patientSaysMax = t.patient_says_max;
  model.contractionVisible = t.contraction_visible;
  model.atSearchLimit = t.at_search_limit;
  model.holding = t.holding;
  model.hands = toHands(status.hands);
  model.complete = t.complete;
  model.latched = status.latched;
  return model;
}

wizard::PlacementModel placementModel(const bedside::ActivityStatus& status) {
  return {status.placement_released, status.placement_remaining_s, status.placement_timed_out};
}

wizard::TeachInModel teachInModel(const bedside::ActivityStatus& status) {
  wizard::TeachInModel model;
  model.taught = status.teach.taught;
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      model.angles_deg[i][j] = status.teach.angles[i][j] * kToDeg;
    }
  }
  model.teaching = status.teach.teaching;
  for (int pose : {bedside::kTeachRest, bedside::kTeachMouth}) {
    const auto i = static_cast<std::size_t>(pose);
    if (status.teach.cannot_hold[i]) {
      model.cannotHold[i] = QString::fromStdString(
          setup::teachCannotHoldMessage(pose == bedside::kTeachMouth ? "mouth" : "rest",
                                        status.teach.slid_joint[i], status.teach.slid_rad[i]));
    }
  }
  model.hands = toHands(status.hands);
  model.placement = placementModel(status);
  model.latched = status.latched;
  return model;
}

QVector<wizard::PoseRow> poseRows(const bedside::PoseStatus& poses,
                                  const std::vector<Eigen::Vector3d>& suggested) {
  QVector<wizard::PoseRow> rows;
  const ArmGeometry nominal = PoseCalibrationOptions{}.nominal;
  for (int i = 0; i < poses.count && i < static_cast<int>(suggested.size()); ++i) {
    wizard::PoseRow row;
    const Eigen::Vector3d& s = suggested[static_cast<std::size_t>(i)];
    row.suggested_deg = {s.x() * kToDeg, s.y() * kToDeg, s.z() * kToDeg};
    row.state = static_cast<wizard::PoseRow::State>(poses.poses[static_cast<std::size_t>(i)].state);
    row.handHeld = poses.poses[static_cast<std::size_t>(i)].hand_held;
    const Eigen::Vector3d hand = forwardKinematics(nominal, s);
    row.hand_g = {hand.x(), hand.y(), hand.z()};
    rows.push_back(row);
  }
  return rows;
}

std::vector<CalibrationPose> recordedPoses(const bedside::PoseStatus& poses) {
  using PoseState = setup::PoseCalibrationProcedure::PoseState;
  std::vector<CalibrationPose> recorded;
  for (int i = 0; i < poses.count; ++i) {
    const bedside::PoseSlot& slot = poses.poses[static_cast<std::size_t>(i)];
    if (slot.state == static_cast<std::uint8_t>(PoseState::Recorded)) {
      recorded.push_back({Eigen::Vector3d(slot.angles.data()), Eigen::Vector3d(slot.hand_k.data())});
    }
  }
  return recorded;
}

void showIdentification(wizard::ShoulderModel& model, const std::vector<double>& charges_uC,
                        const std::vector<double>& angles_rad,
                        const setup::ShoulderIdentification* identified) {
  model.time_s.clear();
  model.measured_deg.clear();
  model.simulated_deg.clear();
  for (std::size_t i = 0; i < angles_rad.size(); ++i) {
    model.time_s << static_cast<double>(i) * kSamplePeriod;
    model.measured_deg << angles_rad[i] * kToDeg;
  }
  model.identified = identified != nullptr;
  if (!identified) {
    return;
  }
  const auto& fit = identified->fit;
  std::vector<double> u;
  for (double q : charges_uC) {
    u.push_back(q - fit.input_offset_uC);  // deviations from the operating point, as the fit was computed
  }
  for (double y : identification::simulateArx(fit.model, u, fit.output_offset_rad)) {
    model.simulated_deg << y * kToDeg;
  }
  model.fit_percent = fit.fit_percent;
  model.delay = fit.model.delay;
  model.b0 = fit.model.b0;
  model.a1 = fit.model.a1;
  model.a2 = fit.model.a2;
  model.poles = QVector<std::complex<double>>(identified->design.closed_loop_poles.begin(),
                                              identified->design.closed_loop_poles.end());
}

}  // namespace reachstim::gui
