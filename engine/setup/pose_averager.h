#pragma once
// Averages the encoder angles (and the tracker's hand position, when it sees the hand) over a fixed
// number of ticks while the therapist holds the arm still: one recorded calibration or teach-in pose.
// Tick thread only; real-time safe.

#include "engine/common/tick_io.h"

#include <Eigen/Core>

namespace reachstim::setup {

class PoseAverager {
 public:
  explicit PoseAverager(int samples = 25) : samples_(samples) {}

  void restart() { *this = PoseAverager(samples_); }
  // Adds one tick; invalid encoder readings are skipped.
  void add(const SensorFrame& frame);
  bool complete() const { return angleCount_ >= samples_; }

  Eigen::Vector3d meanAngles() const { return angleSum_ / std::max(angleCount_, 1); }
  // The tracker counts as seen when at least half of the ticks had a valid sample.
  bool trackerSeen() const { return trackerCount_ * 2 >= angleCount_ && trackerCount_ > 0; }
  Eigen::Vector3d meanHand_k() const { return handSum_ / std::max(trackerCount_, 1); }
  // Largest deviation of a single angle reading from the mean: the arm moved while recording.
  double angleSpread() const { return (angleMax_ - angleMin_).maxCoeff(); }

 private:
  int samples_;
  int angleCount_ = 0;
  int trackerCount_ = 0;
  Eigen::Vector3d angleSum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d handSum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angleMin_ = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d angleMax_ = Eigen::Vector3d::Constant(-1e9);
  double lastTrackerTime_ = -1.0;
};

}  // namespace reachstim::setup
