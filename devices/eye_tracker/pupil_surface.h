#pragma once
// Pupil Core's surface messages (docs/REALTIME_GAZE_TRACKING.md 2.3): the msgpack map published under
// `surfaces.<name>` by the Surface Tracker, of which only `gaze_on_surfaces` matters here, zero to many
// gaze samples, each with `norm_pos` (surface coordinates, origin bottom left), `confidence`, `on_surf`
// and `timestamp` (Pupil time, s). Qt-free; any thread; allocates.

#include "devices/interfaces/gaze_source.h"
#include "engine/common/result.h"

#include <cstddef>
#include <vector>

namespace reachstim::pupil {

struct SurfaceGaze {
  double timestamp_s = 0.0;  // Pupil time
  double x = 0.0;            // norm_pos: surface coordinates, origin bottom left
  double y = 0.0;
  double confidence = 0.0;
  bool on_surf = false;
};

// Decodes the message's payload frame. A payload that is not one msgpack map with a well-typed
// `gaze_on_surfaces` list (or that exceeds the decoder's size limits) is an error, never a guess.
Result<std::vector<SurfaceGaze>> decodeSurfaceGaze(const void* data, std::size_t size);

// On-surface gaze with confidence >= minConfidence, as screen points (y flipped to top-left origin)
// on the local clock (local = Pupil time - offset_s). Other samples are dropped, not passed as invalid:
// a low-confidence sample says nothing about where the eye is.
void toScreenPoints(const std::vector<SurfaceGaze>& gaze, double minConfidence, double offset_s,
                    std::vector<GazePoint>& out);

}  // namespace reachstim::pupil
