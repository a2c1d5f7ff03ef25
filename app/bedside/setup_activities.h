#pragma once
// The four set-up procedures of the calibration wizard as activities on the tick thread. Each wraps the
// engine's state machine (engine/setup/) and the simulated hands; the therapist's clicks arrive as
// SetupCommands. Results that need allocation (the kinematic fit, the ARX identification) are computed on
// the GUI thread by SetupController from what the status publishes or, for the step response, from the
// procedure once it is Recorded (it no longer writes its samples then).
//
// Threads: as SupervisedActivity.

#include "app/bedside/supervised_activity.h"
#include "app/bedside/threshold_poses.h"
#include "engine/setup/pose_calibration_procedure.h"
#include "engine/setup/step_response_procedure.h"
#include "engine/setup/teach_recording.h"
#include "engine/setup/threshold_procedure.h"

#include <Eigen/Core>

#include <vector>

namespace reachstim::bedside {

// Thresholds (paper 2.3): place, start the ramp, "motion visible", "maximum tolerated", stop.
class ThresholdActivity final : public SupervisedActivity {
 public:
  // GUI thread. `limits` bound the search (before any maximum is known).
  ThresholdActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits);
  // GUI thread, after the status says complete (the procedure no longer changes its result then).
  StimulationCalibration result(const ActivityStatus& status) const { return status.thresholds.found; }

 private:
  void handle(const Command& command, const SensorFrame& frame, double now_s) noexcept override;
  ActuatorCommand propose(const SensorFrame& frame, double now_s) noexcept override;
  void onSafetyStop() noexcept override { procedure_.stop(); }
  void fill(ActivityStatus& status) const noexcept override;
  int activeJoint() const noexcept override;
  bool busy() const noexcept override { return activeJoint() >= 0; }

  setup::ThresholdConfig config_;  // before procedure_, which is built from it
  setup::ThresholdProcedure procedure_;
  double startAngle_ = 0.0;
  double lastAngle_ = 0.0;
};

// The 12-pose kinematic calibration (paper 2.4.1): the hands hold the arm at a pose, record, next. Without
// simulated hands the therapist releases the brakes for placement (placement_brakes.h) and records with
// the brakes locked again (the arm held still by them) or still released (held still by hand).
class PoseActivity final : public SupervisedActivity {
 public:
  // GUI thread; allocates. `suggested`: at most kMaxPoses poses.
  PoseActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits,
               std::vector<Eigen::Vector3d> suggested);

 private:
  void handle(const Command& command, const SensorFrame& frame, double now_s) noexcept override;
  ActuatorCommand propose(const SensorFrame& frame, double now_s) noexcept override;
  void fill(ActivityStatus& status) const noexcept override;

  setup::PoseCalibrationProcedure procedure_;
};

// The shoulder step response (paper 2.5.2), identified and designed on the GUI thread once Recorded.
class StepActivity final : public SupervisedActivity {
 public:
  // GUI thread. `medialDeltoid`: onset and maximum from the thresholds.
  StepActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits,
               const MuscleCalibration& medialDeltoid);
  // GUI thread, only while the status says Recorded (the tick then no longer writes the samples, and a
  // new StartStep is only posted after the GUI has finished with them).
  const setup::StepResponseProcedure& recorded() const { return procedure_; }

 private:
  void handle(const Command& command, const SensorFrame& frame, double now_s) noexcept override;
  ActuatorCommand propose(const SensorFrame& frame, double now_s) noexcept override;
  void onSafetyStop() noexcept override { procedure_.stop(); }
  void fill(ActivityStatus& status) const noexcept override;
  int activeJoint() const noexcept override;
  bool busy() const noexcept override;

  setup::StepResponseProcedure procedure_;
  MuscleCalibration medialDeltoid_;
};

// Teach-in of the rest and mouth poses: place the arm, lock, average one second of encoder readings. That
// second is also the holding check (setup::HoldingCheck): a pose whose locked joint slides is not taught,
// the status says which joint slid how far, and the simulated hands take the arm where it is and hold it.
class TeachActivity final : public SupervisedActivity {
 public:
  // GUI thread.
  TeachActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits)
      : SupervisedActivity(ActivityKind::TeachIn, backends, emergencyStop, limits) {}

 private:
  void handle(const Command& command, const SensorFrame& frame, double now_s) noexcept override;
  ActuatorCommand propose(const SensorFrame& frame, double now_s) noexcept override;
  void fill(ActivityStatus& status) const noexcept override;
  bool busy() const noexcept override { return taught_.teaching >= 0; }

  setup::TeachRecording recording_;
  TeachStatus taught_;
};

}  // namespace reachstim::bedside
