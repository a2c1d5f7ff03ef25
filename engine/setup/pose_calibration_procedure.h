#pragma once
// The 12-pose kinematic calibration (paper section 2.4.1): the therapist places the unlocked arm at each
// suggested pose; holding still, the encoder angles and the tracker's hand position are averaged over
// one second; once every pose is recorded, the 9 parameters are fitted (Gauss-Newton). Any pose can be
// recorded again, e.g. when the fit's residual is high or the tracker missed the hand.
//
// States per pose: Pending -> Recording -> Recorded | Failed (tracker did not see the hand, arm moved).
// step(), record() and redo() are tick-thread, real-time safe; configure() and fit() allocate.

#include "engine/common/result.h"
#include "engine/common/tick_io.h"
#include "engine/kinematics/pose_calibration.h"
#include "engine/setup/pose_averager.h"

#include <vector>

namespace reachstim::setup {

class PoseCalibrationProcedure {
 public:
  enum class PoseState { Pending, Recording, Recorded, Failed };

  // Allocates. `suggested`: where the wizard asks the therapist to put the arm.
  void configure(std::vector<Eigen::Vector3d> suggested, int samplesPerPose = 25,
                 double maxSpread_rad = 0.02);

  int poseCount() const { return static_cast<int>(suggested_.size()); }
  const Eigen::Vector3d& suggested(int i) const { return suggested_[static_cast<size_t>(i)]; }
  PoseState state(int i) const { return states_[static_cast<size_t>(i)]; }
  // The first pose not yet recorded, or -1 when all are.
  int nextPending() const;
  bool allRecorded() const { return nextPending() < 0 && recording_ < 0; }

  // Therapist: the arm is at pose i and held still; averaging starts with the next tick.
  void record(int i);
  void redo(int i) { record(i); }
  // All brakes released and no stimulation: the therapist moves the arm.
  ActuatorCommand step(const SensorFrame& frame);

  const std::vector<CalibrationPose>& recorded() const { return poses_; }
  // The 9-parameter fit over the recorded poses. Allocates.
  Result<PoseCalibrationResult> fit(const PoseCalibrationOptions& options = {}) const;

 private:
  std::vector<Eigen::Vector3d> suggested_;
  std::vector<CalibrationPose> poses_;
  std::vector<PoseState> states_;
  PoseAverager averager_;
  double maxSpread_ = 0.02;
  int recording_ = -1;
  PoseState stateBeforeRecording_ = PoseState::Pending;  // of the pose now recording
};

}  // namespace reachstim::setup
