#pragma once
// Every frame of a replay folder through the marker tracker, in order: what `reachstim-cli track` writes
// and what the tests and the benchmark measure. The same MarkerTracker the live camera's thread runs.
//
// Threads: any thread but the tick; allocates and reads files.

#include "devices/camera/replay_folder.h"

#include <functional>

namespace reachstim::camera {

struct FrameObservations {
  std::int64_t frame = 0;
  double time_s = 0.0;
  std::vector<MarkerObservation> markers;  // in the order of markers.json
};

// Calls `each` per frame; stops at the first image that cannot be read, with that error.
Result<bool> trackReplay(const ReplayFolder& folder,
                         const std::function<void(const FrameObservations&)>& each);

}  // namespace reachstim::camera
