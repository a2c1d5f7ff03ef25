#pragma once
// A Kinect v1 through libfreenect (docs/CAMERA_TRACKER.md "Kinect v1"): only the camera subdevice
// (not the motor or the microphones), 640x480 RGB with depth registered to it in mm (0 = no reading).
// libfreenect delivers frames from inside freenect_process_events_timeout(), which a thread of this
// class calls with a 100 ms timeout (the call without timeout can wait forever when no device answers);
// the newest colour and depth pair waits here for next().
//
// Threads: open() and the destructor on one thread that is not the tick; next() on the camera
// tracker's thread; description() any thread.

#include "devices/camera/frame_source.h"

#include <memory>

namespace reachstim::camera {

struct Kinect1Device;  // libfreenect's context and device, the event thread and the frame hand-over

class Kinect1Source final : public FrameSource {
 public:
  // Opens device `index` and starts its streams. The error is one line: no Kinect connected, or the
  // device could not be opened (with what a permission failure means and how to grant access).
  static Result<std::unique_ptr<Kinect1Source>> open(int index = 0);
  ~Kinect1Source() override;

  Result<bool> next(CameraFrame* frame, int timeout_ms) override;
  std::string description() const override;

 private:
  explicit Kinect1Source(std::unique_ptr<Kinect1Device> device);
  std::unique_ptr<Kinect1Device> device_;
};

// The one line for a failed freenect_open_device() (return code `code`), for the error and its test.
std::string kinectOpenError(int index, int code);
// The udev rule file that grants access to the Kinect v1 (resources/udev/).
inline constexpr const char* kKinectUdevRule = "99-reachstim-kinect.rules";

}  // namespace reachstim::camera
