// What Pupil Capture's IPC backbone delivers as a surface message's payload (docs/REALTIME_GAZE_TRACKING.md
// 2.3): any bytes. Properties: decoding never crashes; the screen points of a decoded message lie on
// the screen (0..1) and never outnumber its samples.
#include "devices/eye_tracker/pupil_surface.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

using namespace reachstim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto decoded = pupil::decodeSurfaceGaze(data, size);
  if (!decoded) {
    return 0;
  }
  std::vector<GazePoint> points;
  pupil::toScreenPoints(*decoded, 0.6, 12.5, points);
  if (points.size() > decoded->size()) {
    std::abort();
  }
  for (const GazePoint& p : points) {
    if (!p.valid || !(p.x >= 0.0 && p.x <= 1.0) || !(p.y >= 0.0 && p.y <= 1.0)) {
      std::abort();
    }
  }
  return 0;
}
