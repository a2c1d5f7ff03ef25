#pragma once
// The camera's picture of the workspace, for the gaze screen (paper 2.4: the patient chooses among the
// objects the camera sees). Only a real camera (or a replayed recording) has one.

#include <cstdint>
#include <string>
#include <vector>

namespace reachstim {

// Where a marker shows in the image (pixels), for putting its target on the gaze screen over it.
struct MarkerSpot {
  std::string name;  // the marker's name in markers.json ("cup")
  double u_px = 0.0;
  double v_px = 0.0;
};

struct CameraImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row by row
  std::int64_t frame = -1;        // the camera's frame number; -1 before the first
  std::vector<MarkerSpot> spots;  // the markers this frame saw (valid ones only)
};

class CameraView {
 public:
  virtual ~CameraView() = default;
  CameraView() = default;
  CameraView(const CameraView&) = delete;
  CameraView& operator=(const CameraView&) = delete;

  // Copies the newest image into *out when it is newer than out->frame; false otherwise.
  // Any thread but the tick; takes a lock and may allocate.
  virtual bool latestImage(CameraImage* out) const = 0;
};

}  // namespace reachstim
