#pragma once
// The camera as the tick's hand tracker and the task's object locator (paper 2.1): a thread of its own
// pulls frames from a FrameSource, finds every marker (marker_tracking.h), and hands the newest hand
// sample to the tick through a LatestValue (lock-free, so latest() is real-time safe). The marker named
// "hand" is the hand; every other marker is a task object, located by its name.
//
// Threads: construction and destruction on a thread that is not the tick; latest() on the tick thread;
// locateObjects(), latestImage(), status() on any thread but the tick.

#include "devices/camera/frame_source.h"
#include "devices/interfaces/camera_view.h"
#include "devices/interfaces/hand_tracker.h"
#include "devices/interfaces/object_locator.h"
#include "engine/runtime/latest_value.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace reachstim::camera {

struct CameraStatus {
  bool running = true;      // false once the source failed for good
  std::string failure;      // why not, one line
  std::int64_t frames = 0;  // frames tracked so far
};

// TrackerSample as plain numbers (Eigen's vectors are not trivially copyable, as LatestValue needs).
struct HandSample {
  double time_s = 0.0;
  double hand_k[3] = {0, 0, 0};
  bool valid = false;
};

class CameraTracker final : public HandTracker, public ObjectLocator, public CameraView {
 public:
  // Starts the tracking thread.
  CameraTracker(std::unique_ptr<FrameSource> source, CameraSetup setup);
  ~CameraTracker() override;

  // The newest frame's hand marker, valid = false when that frame did not see it (and before the first
  // frame); its time_s is the frame's. Tick thread only; real-time safe.
  TrackerSample latest() override;
  // Each named object's marker in the newest frame (camera frame, m); NaN for a name markers.json does
  // not list or the newest frame did not see. `seed` does not matter to a camera.
  std::vector<Eigen::Vector3d> locateObjects(const std::vector<std::string>& names,
                                             std::uint64_t seed) const override;
  bool latestImage(CameraImage* out) const override;

  CameraStatus status() const;
  // Waits up to `timeout_ms` for the first tracked frame; false when none came or the source failed.
  // Any thread but the tick; blocks.
  bool waitForFirstFrame(int timeout_ms) const;
  std::string description() const { return description_; }

 private:
  void run();

  std::unique_ptr<FrameSource> source_;
  CameraSetup setup_;
  std::string description_;
  LatestValue<HandSample> hand_;
  HandSample taken_;  // the tick's copy of the newest hand sample
  std::atomic<bool> stop_{false};

  mutable std::mutex mutex_;              // guards what follows (never taken by the tick)
  std::vector<Eigen::Vector3d> objects_;  // by marker, NaN when the newest frame did not see it
  CameraImage image_;
  CameraStatus status_;
  mutable std::condition_variable tracked_;  // a frame was tracked, or the source failed

  std::thread thread_;  // last: starts after everything it uses exists
};

}  // namespace reachstim::camera
