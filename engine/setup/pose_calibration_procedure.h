#pragma once
// The 12-pose kinematic calibration (paper section 2.4.1): the therapist places the unlocked arm at each
// suggested pose; holding still, the encoder angles and the tracker's hand position are averaged over
// one second; once every pose is recorded, the 9 parameters are fitted (Gauss-Newton). Any pose can be
// recorded again, e.g. when the fit's residual is high or the tracker missed the hand.
//
// How the arm's weight is carried while a pose records (PoseLoading) decides what the fit learns. The
// paper's therapist holds the arm, so "no loading/deformation of the exoskeleton by the arm weight takes
// place" (paper section 4) and the calibrated kinematics miss the arm's sag in its shells in use: the
// paper's 2.3 cm between tracker and exoskeleton (Table 3). Ours records with the brakes holding the
// exoskeleton and the therapist's hands off, so the arm hangs in its shells as it will in every trial
// and the fit takes most of that sag in (docs/VIRTUAL_PATIENT.md 4.2, README "Results"). A resting pose
// is also a holding check (holding_check.h): when the locked brakes cannot hold the arm there, the
// recording stops as soon as a joint has slid 2 deg, the pose fails, and it is recorded again held by
// the therapist's hands (loading(i) says which), so a pose the brakes cannot hold is never dropped.
//
// States per pose: Pending -> Recording -> Recorded | Failed (tracker did not see the hand, arm moved).
// step(), record() and redo() are tick-thread, real-time safe; configure() and fit() allocate.

#include "engine/common/result.h"
#include "engine/common/tick_io.h"
#include "engine/kinematics/pose_calibration.h"
#include "engine/setup/holding_check.h"
#include "engine/setup/pose_averager.h"

#include <vector>

namespace reachstim::setup {

enum class PoseLoading {
  CarriedByHands,   // the paper: brakes released, the therapist holds the arm still while it records
  RestingInShells,  // ours: brakes locked, hands off, the arm's weight in the shells while it records
};

class PoseCalibrationProcedure {
 public:
  enum class PoseState { Pending, Recording, Recorded, Failed };

  // With RestingInShells the arm hangs this long in its shells (brakes locked, hands off) before the
  // averaging starts: the soft tissue settles and the tracker (50 ms late) sees the settled hand.
  static constexpr int kSettleTicks = 8;  // 0.32 s

  // Allocates. `suggested`: where the wizard asks the therapist to put the arm.
  void configure(std::vector<Eigen::Vector3d> suggested, PoseLoading loading = PoseLoading::RestingInShells,
                 int samplesPerPose = 25, double maxSpread_rad = 0.02);
  PoseLoading loading() const { return loading_; }
  // How pose i records next: the procedure's loading, or CarriedByHands once the brakes could not hold
  // the arm resting there.
  PoseLoading loading(int i) const { return poseLoading_[static_cast<size_t>(i)]; }

  int poseCount() const { return static_cast<int>(suggested_.size()); }
  const Eigen::Vector3d& suggested(int i) const { return suggested_[static_cast<size_t>(i)]; }
  PoseState state(int i) const { return states_[static_cast<size_t>(i)]; }
  // The first pose not yet recorded, or -1 when all are.
  int nextPending() const;
  bool allRecorded() const { return nextPending() < 0 && recording_ < 0; }
  // The pose now recording, or -1.
  int recordingPose() const { return recording_; }

  // Therapist: the arm is at pose i and held still (CarriedByHands) or resting in its shells with the hands
  // off (RestingInShells); averaging starts with the next tick (after kSettleTicks when resting).
  void record(int i);
  void redo(int i) { record(i); }
  // No stimulation; the brakes released (the therapist moves the arm), except while a RestingInShells pose
  // records: then they hold the exoskeleton.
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
  PoseLoading loading_ = PoseLoading::RestingInShells;
  std::vector<PoseLoading> poseLoading_;
  HoldingCheck holding_;
  int settleLeft_ = 0;
  int recording_ = -1;
  PoseState stateBeforeRecording_ = PoseState::Pending;  // of the pose now recording
};

}  // namespace reachstim::setup
