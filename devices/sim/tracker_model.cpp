#include "devices/sim/tracker_model.h"

#include <Eigen/Geometry>

namespace reachstim::sim {

Eigen::Matrix3d trackerRotation(const Eigen::Vector3d& e) {
  return (Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TrackerModel::TrackerModel(const SubjectParams& subject, std::uint64_t seed)
    : params_(subject.sensors),
      rotation_(trackerRotation(subject.tracker_euler_rad)),
      translation_(subject.tracker_translation_m),
      rng_(seed) {}

void TrackerModel::capture(double now_s, const Eigen::Vector3d& hand_global, bool visible) {
  next_capture_s_ += 1.0 / params_.tracker_rate_hz;
  // Dropouts come in bursts: a two-state Markov chain per frame.
  in_dropout_ =
      uniform_(rng_) < (in_dropout_ ? params_.tracker_dropout_continue : params_.tracker_dropout_start);
  TrackerSample frame;
  frame.time_s = now_s;
  frame.valid = visible && !in_dropout_;
  if (frame.valid) {
    Eigen::Vector3d p = rotation_.transpose() * (hand_global - translation_);
    p.z() *= 1.0 + params_.tracker_depth_scale_error;  // the camera's own depth calibration
    // Camera z is the optical axis: depth noise is larger than lateral noise (Kinect v1).
    p += Eigen::Vector3d(params_.tracker_noise_lateral_m * normal_(rng_),
                         params_.tracker_noise_lateral_m * normal_(rng_),
                         params_.tracker_noise_depth_m * normal_(rng_));
    frame.hand_k = p;
  }
  ring_[count_ % kRing] = frame;
  ++count_;
}

TrackerSample TrackerModel::latest(double now_s) const {
  for (int i = count_ - 1; i >= 0 && i > count_ - kRing; --i) {
    const TrackerSample& frame = ring_[i % kRing];
    if (frame.time_s + params_.tracker_latency_s <= now_s + 1e-9) {
      return frame;
    }
  }
  return TrackerSample{};
}

}  // namespace reachstim::sim
