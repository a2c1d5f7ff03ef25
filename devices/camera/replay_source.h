#pragma once
// A replay folder (replay_folder.h) played as a camera: frames at their recorded times on the wall clock,
// from the first again after the last (each round's times continue where the last ended), so a demo runs
// as long as the session.
//
// Threads: the camera tracker's thread calls next(); see frame_source.h.

#include "devices/camera/replay_folder.h"

#include <chrono>

namespace reachstim::camera {

class ReplaySource final : public FrameSource {
 public:
  explicit ReplaySource(ReplayFolder folder);

  Result<bool> next(CameraFrame* frame, int timeout_ms) override;
  std::string description() const override { return "replay of " + folder_.dir(); }

 private:
  ReplayFolder folder_;
  double round_s_ = 0.0;  // one pass through the folder, including one frame period after the last
  std::size_t next_ = 0;
  int round_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace reachstim::camera
