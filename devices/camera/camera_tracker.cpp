#include "devices/camera/camera_tracker.h"

#include <cmath>
#include <cstring>

namespace reachstim::camera {

namespace {
constexpr int kWaitMs = 100;  // how often the thread looks at stop_ while no frame comes
}

CameraTracker::CameraTracker(std::unique_ptr<FrameSource> source, CameraSetup setup)
    : source_(std::move(source)),
      setup_(std::move(setup)),
      description_(source_->description()),
      objects_(setup_.markers.size(), Eigen::Vector3d::Constant(std::nan(""))),
      thread_([this] { run(); }) {}

CameraTracker::~CameraTracker() {
  stop_ = true;
  thread_.join();
}

void CameraTracker::run() {
  MarkerTracker tracker(setup_.intrinsics, setup_.markers);
  int hand = -1;
  for (std::size_t i = 0; i < setup_.markers.size(); ++i) {
    if (setup_.markers[i].name == kHandMarker) {
      hand = static_cast<int>(i);
    }
  }
  CameraFrame frame;
  while (!stop_) {
    auto got = source_->next(&frame, kWaitMs);
    if (!got) {
      std::lock_guard lock(mutex_);
      status_.running = false;
      status_.failure = got.error();
      hand_.publish(HandSample{});  // no camera, no hand: never the last position seen
      tracked_.notify_all();
      return;
    }
    if (!*got) {
      continue;
    }
    const std::vector<MarkerObservation> seen = tracker.track(frame.rgb, frame.depth);
    HandSample sample;
    sample.time_s = frame.time_s;
    if (hand >= 0 && seen[static_cast<std::size_t>(hand)].valid) {
      const Eigen::Vector3d& at = seen[static_cast<std::size_t>(hand)].position_k;
      sample = {frame.time_s, {at.x(), at.y(), at.z()}, true};
    }
    hand_.publish(sample);
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < seen.size(); ++i) {
      objects_[i] = seen[i].valid ? seen[i].position_k : Eigen::Vector3d::Constant(std::nan(""));
    }
    image_.width = frame.rgb.cols;
    image_.height = frame.rgb.rows;
    image_.rgb.assign(frame.rgb.datastart, frame.rgb.dataend);
    image_.frame = status_.frames;
    image_.spots.clear();
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (seen[i].valid) {
        image_.spots.push_back({setup_.markers[i].name, seen[i].centroid_px.x(), seen[i].centroid_px.y()});
      }
    }
    ++status_.frames;
    tracked_.notify_all();
  }
}

TrackerSample CameraTracker::latest() {
  hand_.take(&taken_);
  TrackerSample sample;
  sample.time_s = taken_.time_s;
  sample.hand_k = {taken_.hand_k[0], taken_.hand_k[1], taken_.hand_k[2]};
  sample.valid = taken_.valid;
  return sample;
}

std::vector<Eigen::Vector3d> CameraTracker::locateObjects(const std::vector<std::string>& names,
                                                          std::uint64_t /*seed*/) const {
  std::lock_guard lock(mutex_);
  std::vector<Eigen::Vector3d> where;
  for (const auto& name : names) {
    Eigen::Vector3d position = Eigen::Vector3d::Constant(std::nan(""));
    for (std::size_t i = 0; i < setup_.markers.size(); ++i) {
      if (setup_.markers[i].name == name && name != kHandMarker) {
        position = objects_[i];
      }
    }
    where.push_back(position);
  }
  return where;
}

bool CameraTracker::latestImage(CameraImage* out) const {
  std::lock_guard lock(mutex_);
  if (image_.frame < 0 || image_.frame == out->frame) {
    return false;
  }
  *out = image_;
  return true;
}

bool CameraTracker::waitForFirstFrame(int timeout_ms) const {
  std::unique_lock lock(mutex_);
  tracked_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [this] { return status_.frames > 0 || !status_.running; });
  return status_.frames > 0;
}

CameraStatus CameraTracker::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace reachstim::camera
