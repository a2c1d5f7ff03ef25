#include "engine/setup/pose_calibration_procedure.h"

namespace reachstim::setup {

void PoseCalibrationProcedure::configure(std::vector<Eigen::Vector3d> suggested, PoseLoading loading,
                                         int samplesPerPose, double maxSpread_rad) {
  loading_ = loading;
  poseLoading_.assign(suggested.size(), loading);
  // The holding check watches the whole recording, settling and averaging.
  holding_ =
      HoldingCheck({(kSettleTicks + samplesPerPose) * kSamplePeriod, HoldingCheckConfig{}.slide_limit_rad});
  suggested_ = std::move(suggested);
  poses_.assign(suggested_.size(), CalibrationPose{});
  states_.assign(suggested_.size(), PoseState::Pending);
  averager_ = PoseAverager(samplesPerPose);
  maxSpread_ = maxSpread_rad;
  recording_ = -1;
}

int PoseCalibrationProcedure::nextPending() const {
  for (size_t i = 0; i < states_.size(); ++i) {
    if (states_[i] != PoseState::Recorded) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void PoseCalibrationProcedure::record(int i) {
  if (i < 0 || i >= poseCount()) {
    return;
  }
  if (recording_ >= 0 && recording_ != i) {
    // The therapist moved on before this pose was done: it is as it was before its recording began.
    states_[static_cast<size_t>(recording_)] = stateBeforeRecording_;
  }
  if (recording_ != i) {
    stateBeforeRecording_ = states_[static_cast<size_t>(i)];
  }
  recording_ = i;
  states_[static_cast<size_t>(i)] = PoseState::Recording;
  averager_.restart();
  const bool resting = loading(i) == PoseLoading::RestingInShells;
  settleLeft_ = resting ? kSettleTicks : 0;
  if (resting) {
    holding_.start();
  }
}

ActuatorCommand PoseCalibrationProcedure::step(const SensorFrame& frame) {
  ActuatorCommand command = ActuatorCommand::safe();
  command.brakes_lock = {false, false, false};
  if (recording_ < 0) {
    return command;
  }
  const auto i = static_cast<size_t>(recording_);
  if (poseLoading_[i] == PoseLoading::RestingInShells) {
    command.brakes_lock = {true, true, true};
    if (holding_.step(frame) == HoldingCheck::State::Slid) {
      // The brakes cannot hold the arm resting here: stop before the slide becomes a drop; the therapist
      // takes the arm and records this pose holding it.
      states_[i] = PoseState::Failed;
      poseLoading_[i] = PoseLoading::CarriedByHands;
      recording_ = -1;
      return command;
    }
  }
  if (settleLeft_ > 0) {
    --settleLeft_;
    return command;
  }
  averager_.add(frame);
  if (averager_.complete()) {
    const bool good = averager_.trackerSeen() && averager_.angleSpread() <= maxSpread_;
    states_[i] = good ? PoseState::Recorded : PoseState::Failed;
    if (good) {
      poses_[i] = CalibrationPose{averager_.meanAngles(), averager_.meanHand_k()};
    }
    recording_ = -1;
  }
  return command;
}

Result<PoseCalibrationResult> PoseCalibrationProcedure::fit(const PoseCalibrationOptions& options) const {
  std::vector<CalibrationPose> usable;
  for (size_t i = 0; i < poses_.size(); ++i) {
    if (states_[i] == PoseState::Recorded) {
      usable.push_back(poses_[i]);
    }
  }
  return calibrateKinematics(usable, options);
}

}  // namespace reachstim::setup
