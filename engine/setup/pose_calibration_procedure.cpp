#include "engine/setup/pose_calibration_procedure.h"

namespace reachstim::setup {

void PoseCalibrationProcedure::configure(std::vector<Eigen::Vector3d> suggested, int samplesPerPose,
                                         double maxSpread_rad) {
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
}

ActuatorCommand PoseCalibrationProcedure::step(const SensorFrame& frame) {
  ActuatorCommand command = ActuatorCommand::safe();
  command.brakes_lock = {false, false, false};
  if (recording_ < 0) {
    return command;
  }
  averager_.add(frame);
  if (averager_.complete()) {
    const auto i = static_cast<size_t>(recording_);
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
