#pragma once
// A Kinect-class marker tracker (paper 2.1): frames at 30 Hz of the TRUE hand marker position,
// expressed in the camera frame by the inverse of equation (3), p_k = R_k^T (p_g - t_k), with
// lateral and depth noise, a delivery latency and Markov dropouts. Fixed-size ring, no allocation.

#include "devices/sim/subject.h"
#include "engine/common/tick_io.h"

#include <Eigen/Core>

#include <array>
#include <random>

namespace reachstim::sim {

// R_k(phi, theta, psi) = Rz(phi) Ry(theta) Rx(psi), the Z-Y-X Euler convention of equation (3).
// Any thread; real-time safe.
Eigen::Matrix3d trackerRotation(const Eigen::Vector3d& euler_rad);

class TrackerModel {
 public:
  // Any thread before the simulation starts; not real-time safe.
  TrackerModel(const SubjectParams& subject, std::uint64_t seed);
  // True when a camera frame is due at or before now_s. Tick thread; real-time safe.
  bool frameDue(double now_s) const { return now_s + 1e-9 >= next_capture_s_; }
  // Takes the due frame of the marker at hand_global; `visible` = false forces a dropout.
  // Tick thread; real-time safe.
  void capture(double now_s, const Eigen::Vector3d& hand_global, bool visible);
  // The newest frame delivered by now_s (valid = false before the first one and during dropouts).
  // Tick thread; real-time safe.
  TrackerSample latest(double now_s) const;

 private:
  static constexpr int kRing = 16;
  SensorParams params_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_;
  double next_capture_s_ = 0.0;
  std::array<TrackerSample, kRing> ring_{};
  int count_ = 0;  // frames captured so far; ring_[(count_-1) % kRing] is the newest
  bool in_dropout_ = false;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace reachstim::sim
