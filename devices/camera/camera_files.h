#pragma once
// The camera's configuration files, shared by the replay folders and the Kinect (docs/CAMERA_TRACKER.md):
//   intrinsics.json  {"width", "height", "fx", "fy", "cx", "cy", "depth_scale_m"}
//   markers.json     [{"name", "hsv_min": [h, s, v], "hsv_max": [h, s, v], "radius_m"}, ...]
// Every error is one line naming the file and what was wrong.
//
// Threads: any thread but the tick; allocates and reads files.

#include "devices/camera/marker_tracking.h"
#include "engine/common/result.h"

#include <string>
#include <vector>

namespace reachstim::camera {

// The markers of a camera without a markers.json: a red hand ball, a green cup and a blue item
// (docs/CAMERA_TRACKER.md "Markers"); the shipped recording uses them too.
std::vector<MarkerSpec> defaultMarkers();

Result<CameraIntrinsics> readIntrinsicsFile(const std::string& path);
Result<std::vector<MarkerSpec>> readMarkersFile(const std::string& path);

// The same as JSON text, for writing a folder (the scene generator, tools/marker_scene).
std::string intrinsicsJson(const CameraIntrinsics& intrinsics);
std::string markersJson(const std::vector<MarkerSpec>& markers);

}  // namespace reachstim::camera
