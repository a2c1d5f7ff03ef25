#pragma once
// Where the camera tracker's frames come from: a Kinect v1 (kinect1_source.h) or a recorded folder
// (replay_source.h). The tracker's own thread pulls frames one by one.
//
// Threads: one thread (the camera tracker's) calls next(); construction and destruction on another.

#include "devices/camera/marker_tracking.h"
#include "engine/common/result.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace reachstim::camera {

struct CameraFrame {
  std::int64_t index = 0;  // the frame's number
  double time_s = 0.0;     // when it was seen, on the source's clock
  cv::Mat rgb;             // 8-bit RGB
  cv::Mat depth;           // 16-bit, registered to rgb, in the intrinsics' depth unit; 0 = no reading
};

// What the camera sees with: its intrinsics and the markers to look for.
struct CameraSetup {
  CameraIntrinsics intrinsics;
  std::vector<MarkerSpec> markers;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  FrameSource() = default;
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // Waits up to `timeout_ms` for the next frame: true with *frame filled, false when none came in time;
  // an error when the source failed for good (a file that cannot be read, the device gone).
  // The tracker's thread only; blocks, allocates.
  virtual Result<bool> next(CameraFrame* frame, int timeout_ms) = 0;
  // For the therapist ("Kinect v1 (serial ...)", "replay of DIR"). Any thread.
  virtual std::string description() const = 0;
};

}  // namespace reachstim::camera
