#include "devices/camera/replay_tracking.h"

namespace reachstim::camera {

Result<bool> trackReplay(const ReplayFolder& folder,
                         const std::function<void(const FrameObservations&)>& each) {
  MarkerTracker tracker(folder.setup().intrinsics, folder.setup().markers);
  for (std::size_t i = 0; i < folder.entries().size(); ++i) {
    auto frame = folder.readFrame(i);
    if (!frame) {
      return Error{frame.error()};
    }
    each({frame->index, frame->time_s, tracker.track(frame->rgb, frame->depth)});
  }
  return true;
}

}  // namespace reachstim::camera
