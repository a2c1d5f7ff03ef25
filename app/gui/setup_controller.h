#pragma once
// The set-up session behind the calibration wizard: starts each step's engine activity on the session
// loop, forwards the therapist's clicks to it, turns its status into the pages' models, computes what must
// not run in the tick (the 9-parameter fit, the ARX identification and pole-placement design, the model's
// simulated response) and collects the SetupResult, stored as calibration.json
// (app/bedside/files/calibration_json.h).
//
// Threading: GUI thread only, every method and signal.

#include "app/bedside/setup_result.h"
#include "app/gui/bedside_controller.h"
#include "engine/common/result.h"
#include "engine/safety/supervisor.h"
#include "engine/setup/step_response_procedure.h"
#include "widgets/wizard/setup_models.h"

#include <QElapsedTimer>
#include <QObject>

#include <optional>

namespace reachstim::gui {

class SetupController : public QObject {
  Q_OBJECT
 public:
  static constexpr double kSearchLimit_uC = 40.0;  // the threshold ramp's ceiling (ThresholdConfig)
  // The page warns above this. The paper's hand-held poses left 0.4-1.8 cm (Table 2); ours rest in the
  // shells, where the arm's sag changes from pose to pose and the rigid 9-parameter model keeps it in the
  // residual: 1.15-2.19 cm on S1-S5 (README "Results"), while the hand lands closer to its targets.
  static constexpr double kRmsWarning_m = 0.025;

  // GUI thread. The controller must outlive the session.
  explicit SetupController(BedsideController& controller, QObject* parent = nullptr);

  // GUI thread. Problems to fix before anything is stimulated (empty = ready).
  wizard::PreflightModel preflight() const;

  // GUI thread. Each starts its step's activity (a fresh procedure) on the loop.
  void enterThresholds();
  void enterPoses();
  void enterStepResponse();
  void enterTeachIn();
  // GUI thread. Holds the arm (everything locked, nothing stimulated).
  void hold();

  // GUI thread. Thresholds (index(Muscle) arguments).
  void placeArmForMuscle(int muscle);
  void startRamp(int muscle);
  void motionVisible();
  void maximumTolerated();
  void stopRamp();
  // 12 poses.
  void guideToPose(int pose);
  void recordPose(int pose);
  // Without simulated hands: release the brakes for placement by hand (true) or lock them (false).
  void placementBrakes(bool release);
  // GUI thread. Whether the backend has the simulated therapist's hands (else the therapist's own).
  bool simulatedHands() const;
  // Step response.
  void placeArmForStep();
  void startStep();
  void stopStep();
  void acceptShoulder();
  // Teach-in (wizard::TeachInPage::kRest / kMouth).
  void guideToTeachPose(int which);
  void teach(int which);

  // GUI thread. Store the current step's result (false when it is not complete).
  bool acceptThresholds();
  bool acceptPoses();
  bool acceptTeachIn();

  // GUI thread. What the set-up has produced so far.
  const bedside::SetupResult& result() const { return result_; }
  bool complete() const;
  wizard::SummaryModel summary() const;
  // GUI thread. Writes <dir>/calibration.json; the path on success.
  Result<QString> store(const QString& dir);
  // GUI thread. Ends the set-up: holds the arm and emits finished().
  void finish();
  // GUI thread. Wall-clock time since enterThresholds() first ran, s (the wizard's completion time).
  double wallSeconds() const { return wall_.isValid() ? wall_.elapsed() / 1000.0 : 0.0; }

 signals:
  void thresholdsChanged(const wizard::ThresholdModel& model);
  void posesChanged(const wizard::PoseModel& model);
  void shoulderChanged(const wizard::ShoulderModel& model);
  void teachInChanged(const wizard::TeachInModel& model);
  void stimulatingChanged(bool stimulating);
  void finished(const bedside::SetupResult& result);

 private:
  void startActivity(std::shared_ptr<bedside::Activity> activity);
  bool post(const Command& command);
  void onStatus();
  void updatePoses(const bedside::ActivityStatus& status);
  void updateShoulder(const bedside::ActivityStatus& status);
  SafetyLimits calibratedLimits() const;

  BedsideController& controller_;
  bedside::SetupResult result_;
  bool thresholdsDone_ = false, posesDone_ = false, shoulderDone_ = false, teachDone_ = false;
  bedside::ActivityStatus status_;
  bool stimulating_ = false;
  std::uint32_t posted_ = 0;  // commands posted to the current activity
  double simulated_s_ = 0.0;  // bedside time of the activities already left
  QElapsedTimer wall_;

  // 12 poses: the suggestions, the fit of the current recordings.
  std::vector<Eigen::Vector3d> suggested_;
  std::vector<std::uint8_t> fittedStates_;
  std::optional<PoseCalibrationResult> fit_;
  std::vector<CalibrationPose> fittedPoses_;
  QString fitError_;
  // Step response: the model shown until the next recording starts.
  wizard::ShoulderModel shoulder_;
  std::optional<setup::ShoulderIdentification> identified_;
  bool stepRestarting_ = false;
  std::vector<double> stepCharges_, stepAngles_;
};

}  // namespace reachstim::gui
