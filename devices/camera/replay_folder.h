#pragma once
// A recorded RGB-D sequence (docs/CAMERA_TRACKER.md "Replay folders"): intrinsics.json, markers.json
// (camera_files.h) and frames.csv with the header `frame,time_s,color,depth`, the image names relative to
// the folder (colour an 8-bit RGB PNG, depth a 16-bit PNG of the same size).
//
// Threads: any thread but the tick; allocates and reads files.

#include "devices/camera/frame_source.h"

#include <string>
#include <vector>

namespace reachstim::camera {

struct ReplayEntry {
  std::int64_t frame = 0;
  double time_s = 0.0;
  std::string color_path;  // absolute (the folder joined with the CSV's name)
  std::string depth_path;
};

class ReplayFolder {
 public:
  // Reads the three files and checks that every listed image exists; the error is one line naming the
  // file and what was wrong.
  static Result<ReplayFolder> open(const std::string& dir);

  const std::string& dir() const { return dir_; }
  const CameraSetup& setup() const { return setup_; }
  const std::vector<ReplayEntry>& entries() const { return entries_; }
  // Frame i's images, checked against the intrinsics' size and the image types.
  Result<CameraFrame> readFrame(std::size_t i) const;

 private:
  std::string dir_;
  CameraSetup setup_;
  std::vector<ReplayEntry> entries_;
};

}  // namespace reachstim::camera
