#pragma once
// The tracker device spec of BackendOptions::tracker (`--tracker SPEC`, the settings' tracker): when set,
// the bundle's hand tracker and object locator become the colour-marker camera (devices/camera,
// docs/CAMERA_TRACKER.md) whatever the backend.
//
//   kinect1[:DIR]   a Kinect v1 through libfreenect; DIR may hold markers.json and intrinsics.json (else
//                   the default markers and the Kinect's registered-depth intrinsics)
//   replay:DIR      a recorded folder played at its own pace, from the start again after the end
//
// Threads: any thread that is not the tick; allocates, reads files and opens devices.

#include "app/bedside/backends.h"
#include "engine/common/result.h"

#include <string>
#include <vector>

namespace reachstim::backends {

// The tracker specs this build knows, for --help texts and error messages.
std::vector<std::string> knownTrackerSpecs();

struct TrackerSpec {
  std::string kind;  // "kinect1", "replay"
  std::string dir;   // the folder; may be empty for kinect1
};
// Splits and checks `spec` without opening anything; the error names the spec and lists the known kinds.
Result<TrackerSpec> parseTrackerSpec(const std::string& spec);

// `bundle` with its tracker, object locator and camera view replaced by the camera of `spec` (and its
// report); the bundle unchanged when `spec` is empty or `bundle` is an error. The error is one line
// naming the spec and what was wrong (unknown kind, a bad folder, no Kinect, no permission).
Result<bedside::Backends> withTracker(Result<bedside::Backends> bundle, const std::string& spec);

}  // namespace reachstim::backends
