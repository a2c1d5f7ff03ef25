#include "app/gui/setup_controller.h"

#include "app/bedside/files/calibration_json.h"
#include "app/bedside/setup_activities.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/setup_page_models.h"
#include "engine/kinematics/calibration_poses.h"
#include "engine/kinematics/pose_calibration.h"
#include "widgets/indicators/screen_number.h"

#include <QDir>

#include <cmath>

namespace reachstim::gui {

namespace {

JointArray teachTarget(int which) {
  const bedside::SimulatedSetupOptions bedside;  // the poses the headless set-up teaches
  return which == bedside::kTeachMouth ? bedside.mouth : bedside.rest;
}

}  // namespace

SetupController::SetupController(BedsideController& controller, QObject* parent)
    : QObject(parent), controller_(controller), suggested_(suggestedCalibrationPoses()) {
  connect(&controller_, &BedsideController::statusChanged, this, &SetupController::onStatus);
}

wizard::PreflightModel SetupController::preflight() const {
  wizard::PreflightModel model;
  const QString pace = controller_.realTime() ? tr("real time, 25 Hz") : tr("fast mode");
  // Only the virtual patient's whole bundle has the hands and the cues; with a real device, say which.
  model.backend =
      simulatedHands() && controller_.backends().cues
          ? tr("virtual patient %1 (%2)").arg(controller_.options().subject).arg(pace)
          : QString("%1 (%2)").arg(QString::fromStdString(controller_.backends().description), pace);
  if (!controller_.ok()) {
    model.problems << controller_.error();
  }
  for (const auto& problem : SafetySupervisor::preflight(bedside::setupSafetyLimits(kSearchLimit_uC))) {
    model.problems << QString::fromStdString(problem);
  }
  if (controller_.emergencyStopRaised()) {
    model.problems << tr("The emergency stop is raised: reset it in the main window first.");
  }
  return model;
}

SafetyLimits SetupController::calibratedLimits() const {
  return bedside::setupSafetyLimits(result_.stimulation);
}

void SetupController::startActivity(std::shared_ptr<bedside::Activity> activity) {
  if (const auto& current = controller_.current(); current && current->log().hasStatus) {
    simulated_s_ += current->log().status.time_s;
  }
  status_ = bedside::ActivityStatus{};
  posted_ = 0;
  controller_.start(std::move(activity));
}

bool SetupController::post(const Command& command) {
  const auto& current = controller_.current();
  const bool posted = current && current->post(command);
  if (posted) {
    ++posted_;
    onStatus();  // the pages show the click as pending at once, not at the next status
  }
  return posted;
}

void SetupController::enterThresholds() {
  if (!wall_.isValid()) {
    wall_.start();
  }
  startActivity(std::make_shared<bedside::ThresholdActivity>(
      controller_.backends(), controller_.emergencyStopFlag(), bedside::setupSafetyLimits(kSearchLimit_uC)));
}

void SetupController::enterPoses() {
  fit_.reset();
  fittedStates_.clear();
  fitError_.clear();
  startActivity(std::make_shared<bedside::PoseActivity>(
      controller_.backends(), controller_.emergencyStopFlag(), calibratedLimits(), suggested_));
}

void SetupController::enterStepResponse() {
  shoulder_ = wizard::ShoulderModel{};
  identified_.reset();
  startActivity(std::make_shared<bedside::StepActivity>(controller_.backends(),
                                                        controller_.emergencyStopFlag(), calibratedLimits(),
                                                        muscle(result_.stimulation, Muscle::DeltoidMedial)));
}

void SetupController::enterTeachIn() {
  startActivity(std::make_shared<bedside::TeachActivity>(
      controller_.backends(), controller_.emergencyStopFlag(), calibratedLimits()));
}

void SetupController::hold() {
  if (const auto& current = controller_.current();
      current && current->kind() == bedside::ActivityKind::Hold) {
    return;
  }
  const bool calibrated = thresholdsDone_;
  startActivity(std::make_shared<bedside::HoldActivity>(
      controller_.backends(), controller_.emergencyStopFlag(),
      calibrated ? calibratedLimits() : bedside::setupSafetyLimits(kSearchLimit_uC)));
}

// --- clicks ---

void SetupController::placeArmForMuscle(int m) {
  post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1,
                            bedside::thresholdPose(kAllMuscles[static_cast<std::size_t>(m)])));
}
void SetupController::startRamp(int m) {
  post(bedside::makeCommand(bedside::SetupCommand::StartMuscle, m));
}
void SetupController::motionVisible() {
  post(bedside::makeCommand(bedside::SetupCommand::MotionVisible));
}
void SetupController::maximumTolerated() {
  post(bedside::makeCommand(bedside::SetupCommand::MaximumTolerated));
}
void SetupController::stopRamp() {
  post(bedside::makeCommand(bedside::SetupCommand::StopRamp));
}

void SetupController::guideToPose(int pose) {
  if (pose >= 0 && pose < static_cast<int>(suggested_.size())) {
    const Eigen::Vector3d& s = suggested_[static_cast<std::size_t>(pose)];
    // Placed, the brakes lock and the hands let go: the pose records resting in its shells; one the brakes
    // could not hold resting is held by the hands while it records.
    const bool handHeld = status_.kind == bedside::ActivityKind::Poses && pose < status_.poses.count &&
                          status_.poses.poses[static_cast<std::size_t>(pose)].hand_held;
    post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, handHeld ? 0 : 1, {s.x(), s.y(), s.z()}));
  }
}
void SetupController::recordPose(int pose) {
  post(bedside::makeCommand(bedside::SetupCommand::RecordPose, pose));
}
void SetupController::placementBrakes(bool release) {
  post(bedside::makeCommand(release ? bedside::SetupCommand::ReleaseBrakesForPlacement
                                    : bedside::SetupCommand::LockBrakesAfterPlacement));
}
bool SetupController::simulatedHands() const {
  return controller_.backends().hands != nullptr;
}

void SetupController::placeArmForStep() {
  post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1, bedside::SimulatedSetupOptions{}.rest));
}
void SetupController::startStep() {
  identified_.reset();
  shoulder_.identified = false;
  shoulder_.accepted = false;
  shoulder_.error.clear();
  // Until the tick shows the new recording running, a Recorded status is the old one, whose samples the
  // tick is about to clear: they must not be read.
  stepRestarting_ = post(bedside::makeCommand(bedside::SetupCommand::StartStep));
}
void SetupController::stopStep() {
  post(bedside::makeCommand(bedside::SetupCommand::StopStep));
}

void SetupController::guideToTeachPose(int which) {
  post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1, teachTarget(which)));
}
void SetupController::teach(int which) {
  post(bedside::makeCommand(bedside::SetupCommand::Teach, which));
}

// --- results ---

bool SetupController::acceptThresholds() {
  if (status_.kind != bedside::ActivityKind::Thresholds || !status_.thresholds.complete) {
    return false;
  }
  result_.stimulation = status_.thresholds.found;
  thresholdsDone_ = true;
  return true;
}

bool SetupController::acceptPoses() {
  if (!fit_) {
    return false;
  }
  post(bedside::makeCommand(bedside::SetupCommand::LockAndLetGo));
  result_.kinematics = *fit_;
  result_.poses = fittedPoses_;
  posesDone_ = true;
  return true;
}

void SetupController::acceptShoulder() {
  if (!identified_) {
    return;
  }
  result_.shoulder = *identified_;
  result_.step_charges = stepCharges_;
  result_.step_angles = stepAngles_;
  shoulderDone_ = true;
  shoulder_.accepted = true;
  emit shoulderChanged(shoulder_);
}

bool SetupController::acceptTeachIn() {
  const bedside::TeachStatus& t = status_.teach;
  if (status_.kind != bedside::ActivityKind::TeachIn || !t.taught[bedside::kTeachRest] ||
      !t.taught[bedside::kTeachMouth]) {
    return false;
  }
  result_.rest = t.angles[bedside::kTeachRest];
  result_.mouth = t.angles[bedside::kTeachMouth];
  teachDone_ = true;
  return true;
}

bool SetupController::complete() const {
  return thresholdsDone_ && posesDone_ && shoulderDone_ && teachDone_;
}

wizard::SummaryModel SetupController::summary() const {
  wizard::SummaryModel model;
  if (thresholdsDone_) {
    QStringList parts;
    for (Muscle m : kAllMuscles) {
      parts << tr("%1 %2–%3 µC")
                   .arg(QString::fromUtf8(name(m).data()))
                   .arg(screenNumber(muscle(result_.stimulation, m).threshold_uC, 1))
                   .arg(screenNumber(muscle(result_.stimulation, m).max_uC, 1));
    }
    model.lines << tr("Thresholds: %1").arg(parts.join(", "));
  }
  if (posesDone_) {
    const auto& arm = result_.kinematics.params.arm;
    model.lines << tr("Kinematics: RMS %1 cm over %2 poses; upper arm %3 cm, forearm %4 cm")
                       .arg(screenNumber(result_.kinematics.rms_m * 100, 2))
                       .arg(result_.poses.size())
                       .arg(screenNumber(arm.l_u * 100, 1))
                       .arg(screenNumber(arm.l_f * 100, 1));
  }
  if (shoulderDone_) {
    model.lines << tr("Shoulder: fit %1 %, delay %2 samples, controller designed")
                       .arg(screenNumber(result_.shoulder.fit.fit_percent, 1))
                       .arg(result_.shoulder.fit.model.delay);
  }
  if (teachDone_) {
    model.lines << tr("Rest and mouth taught");
  }
  model.lines << tr("Bedside time %1 s (simulated), wall-clock %2 s")
                     .arg(screenNumber(
                         result_.duration_s > 0 ? result_.duration_s : simulated_s_ + status_.time_s, 0))
                     .arg(screenNumber(wallSeconds(), 0));
  return model;
}

Result<QString> SetupController::store(const QString& dir) {
  if (!complete()) {
    return Error{"the set-up is not complete"};
  }
  result_.duration_s = simulated_s_ + status_.time_s;
  if (!QDir().mkpath(dir)) {
    return Error{"cannot create '" + dir.toStdString() + "'"};
  }
  const QString path = QDir(dir).filePath("calibration.json");
  if (auto written = bedside::writeCalibrationFile(path, result_); !written) {
    return Error{written.error()};
  }
  return path;
}

void SetupController::finish() {
  hold();
  emit finished(result_);
}

// --- status -> page models ---

void SetupController::onStatus() {
  const auto& current = controller_.current();
  if (!current) {
    return;
  }
  if (current->log().hasStatus) {
    status_ = current->log().status;
  } else {
    status_ = bedside::ActivityStatus{};  // not ticked yet: only the pending clicks are news
    status_.kind = current->kind();
  }
  bool stimulating = false;
  for (double q : status_.charge_uC) {
    stimulating = stimulating || q > 0.0;
  }
  if (stimulating != stimulating_) {
    stimulating_ = stimulating;
    emit stimulatingChanged(stimulating);
  }
  switch (status_.kind) {
    case bedside::ActivityKind::Thresholds: {
      wizard::ThresholdModel model = thresholdModel(status_, kSearchLimit_uC);
      model.pending = posted_ > status_.commands;
      emit thresholdsChanged(model);
      break;
    }
    case bedside::ActivityKind::Poses:
      updatePoses(status_);
      break;
    case bedside::ActivityKind::StepResponse:
      updateShoulder(status_);
      break;
    case bedside::ActivityKind::TeachIn: {
      wizard::TeachInModel model = teachInModel(status_);
      model.pending = posted_ > status_.commands;
      emit teachInChanged(model);
      break;
    }
    case bedside::ActivityKind::Hold:
    case bedside::ActivityKind::Trial:
      break;
  }
}

void SetupController::updatePoses(const bedside::ActivityStatus& status) {
  const bedside::PoseStatus& p = status.poses;
  std::vector<std::uint8_t> states;
  for (int i = 0; i < p.count; ++i) {
    states.push_back(p.poses[static_cast<std::size_t>(i)].state);
  }
  // Fit once every pose is recorded and whenever a redo changed the recordings: the same as
  // PoseCalibrationProcedure::fit() over the published records, here because it allocates.
  const bool allRecorded = p.count > 0 && p.next_pending < 0 && p.recording < 0;
  if (allRecorded && states != fittedStates_) {
    fittedStates_ = states;
    const std::vector<CalibrationPose> recorded = recordedPoses(p);
    auto fit = calibrateKinematics(recorded);
    fit_.reset();
    fitError_.clear();
    if (fit) {
      fit_ = *fit;
      fittedPoses_ = recorded;
    } else {
      fitError_ = QString::fromStdString(fit.error());
    }
  } else if (!allRecorded) {
    fittedStates_.clear();
    fit_.reset();
  }

  wizard::PoseModel model;
  model.poses = poseRows(p, suggested_);
  model.next = p.next_pending;
  model.recording = p.recording;
  model.hands = toHands(status.hands);
  model.hasFit = fit_.has_value();
  model.rmsWarning_m = kRmsWarning_m;
  model.fitError = fitError_;
  if (fit_) {
    model.rms_m = fit_->rms_m;
    model.upperArm_m = fit_->params.arm.l_u;
    model.forearm_m = fit_->params.arm.l_f;
    model.humeralRotation_deg = fit_->params.arm.phi_f * 180.0 / M_PI;
  }
  model.placement = placementModel(status);
  model.latched = status.latched;
  model.pending = posted_ > status.commands;
  emit posesChanged(model);
}

void SetupController::updateShoulder(const bedside::ActivityStatus& status) {
  using S = setup::StepResponseProcedure::State;
  const auto state = static_cast<S>(status.step.state);
  shoulder_.running = setup::StepResponseProcedure::running(state);
  shoulder_.recorded = state == S::Recorded;
  shoulder_.progress = status.step.progress;
  shoulder_.low_uC = status.step.low_uC;
  shoulder_.high_uC = status.step.high_uC;
  shoulder_.hands = toHands(status.hands);
  shoulder_.latched = status.latched;
  shoulder_.pending = posted_ > status.commands;
  stepRestarting_ = stepRestarting_ && !shoulder_.running && !status.latched;
  auto* step = dynamic_cast<bedside::StepActivity*>(controller_.current().get());
  // Only with no click in flight: a command the tick has not taken yet could still change the procedure.
  if (state == S::Recorded && step && !shoulder_.pending && !stepRestarting_ && !identified_ &&
      shoulder_.error.isEmpty()) {
    // Recorded: the tick no longer writes the samples (StepActivity::recorded()).
    const auto& procedure = step->recorded();
    stepCharges_ = procedure.charges();
    stepAngles_ = procedure.angles();
    auto identified = procedure.identify();
    if (identified) {
      identified_ = *identified;
    } else {
      shoulder_.error = QString::fromStdString(identified.error());
    }
    showIdentification(shoulder_, stepCharges_, stepAngles_, identified_ ? &*identified_ : nullptr);
  }
  emit shoulderChanged(shoulder_);
}

}  // namespace reachstim::gui
