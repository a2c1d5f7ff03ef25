#include "engine/setup/pose_averager.h"

namespace reachstim::setup {

void PoseAverager::add(const SensorFrame& frame) {
  if (!frame.angles_valid) {
    return;
  }
  const Eigen::Vector3d a(frame.angles[0], frame.angles[1], frame.angles[2]);
  if (!a.allFinite()) {
    return;
  }
  angleSum_ += a;
  angleMin_ = angleMin_.cwiseMin(a);
  angleMax_ = angleMax_.cwiseMax(a);
  ++angleCount_;
  // The camera runs at its own rate: count each camera sample once.
  if (frame.tracker.valid && frame.tracker.time_s != lastTrackerTime_ && frame.tracker.hand_k.allFinite()) {
    handSum_ += frame.tracker.hand_k;
    ++trackerCount_;
    lastTrackerTime_ = frame.tracker.time_s;
  }
}

}  // namespace reachstim::setup
