#pragma once
// Synthetic RGB-D frames of coloured marker balls with known centres, for the camera tracker's tests,
// its benchmark and the shipped demo recording (resources/camera/demo_replay): a ray-cast of spheres in
// front of a grey table and wall, each pixel's depth the first surface its ray meets, the balls shaded by
// the angle to the camera (which changes V, not H or S), a few mm of depth noise on the balls, rectangles
// of missing depth (0) and grey occluders that hide a ball. Never part of the clinical application.

#include "devices/camera/frame_source.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace reachstim::marker_scene {

struct Ball {
  std::string name;                   // the marker it stands for
  Eigen::Vector3d centre_k{0, 0, 1};  // camera frame (m): x right, y down, z forward
  double radius_m = 0.025;
  std::array<std::uint8_t, 3> rgb{200, 40, 40};
};

// An upright grey box (camera-facing rectangle) at depth z_m that hides what is behind it.
struct Occluder {
  Eigen::Vector2d min_xy_m{0, 0};
  Eigen::Vector2d max_xy_m{0, 0};
  double z_m = 0.5;
};

struct Scene {
  std::vector<Ball> balls;
  std::vector<Occluder> occluders;
  std::vector<cv::Rect> depth_holes;  // pixels with no depth reading (0)
  double depth_noise_m = 0.0015;      // Gaussian, on the balls only
  std::uint64_t seed = 1;
};

// One frame of `scene` seen through `intrinsics` (rgb CV_8UC3 in RGB order, depth CV_16UC1).
camera::CameraFrame render(const Scene& scene, const camera::CameraIntrinsics& intrinsics);

// The ball colour of each default marker (camera_files.h defaultMarkers()).
std::array<std::uint8_t, 3> markerColour(const std::string& name);

// A recorded sequence: the scenes of its frames, `period_s` apart.
struct Sequence {
  camera::CameraSetup setup;
  std::vector<Scene> frames;
  double period_s = 1.0 / 30.0;
};

// The shipped demo: 20 frames, the hand ball moving past a cup and an item; the hand hidden behind an
// occluder in frames 6-7, with half its depth missing in 10-11 and all of it in 14.
Sequence demoSequence();

// Writes `sequence` as a replay folder (replay_folder.h) into `dir` (created), plus truth.csv
// (frame,time_s,marker,visible,x_k,y_k,z_k: each ball's true centre, visible 0 when an occluder hides
// it); the error is one line.
Result<bool> writeSequence(const Sequence& sequence, const std::string& dir);

}  // namespace reachstim::marker_scene
