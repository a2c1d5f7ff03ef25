// The Kinect source of a build without libfreenect (its pkg-config was not found): the spec is known,
// and opening it says what is missing.
#include "devices/camera/kinect1_source.h"

namespace reachstim::camera {

Result<std::unique_ptr<Kinect1Source>> Kinect1Source::open(int /*index*/) {
  return Error{"kinect1: this build has no libfreenect (install libfreenect-dev and rebuild)"};
}

Kinect1Source::~Kinect1Source() = default;
Result<bool> Kinect1Source::next(CameraFrame* /*frame*/, int /*timeout_ms*/) {
  return Error{"kinect1: this build has no libfreenect"};
}
std::string Kinect1Source::description() const {
  return "Kinect v1 (not built)";
}

std::string kinectOpenError(int index, int code) {
  return "kinect1: the Kinect " + std::to_string(index) + " could not be opened (code " +
         std::to_string(code) + ")";
}

}  // namespace reachstim::camera
