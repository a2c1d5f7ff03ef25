#pragma once
// A camera (Kinect class) that reports the hand marker's position in its own frame (paper 2.1, 2.4).

#include "engine/common/tick_io.h"

namespace reachstim {

class HandTracker {
 public:
  virtual ~HandTracker() = default;
  HandTracker() = default;
  HandTracker(const HandTracker&) = delete;
  HandTracker& operator=(const HandTracker&) = delete;

  // The newest sample the camera has delivered (valid = false during a dropout).
  // Real-time thread only; real-time safe.
  virtual TrackerSample latest() = 0;
};

}  // namespace reachstim
