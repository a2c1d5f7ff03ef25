#pragma once
// Colour-marker tracking in one RGB-D frame (paper 2.1: the Kinect finds the coloured hand marker and the
// objects' markers), device-independent and Qt-free: HSV segmentation with cv::inRange, the largest blob,
// its centroid, the blob's median depth (0 = no reading, ignored), pinhole deprojection, and the marker's
// radius added along the viewing ray so the point is the marker's centre. docs/REALTIME_GAZE_TRACKING.md
// section 3.2 gives the formulas and the conventions.
//
// Threads: any thread; allocates (the tracker's own thread, never the tick).

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace reachstim::camera {

// The pinhole model of the colour image the depth is registered to, and the depth image's unit.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  // A Kinect v1's registered depth (docs/REALTIME_GAZE_TRACKING.md 3.2).
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  double depth_scale_m = 0.001;  // metres per depth unit (libfreenect's registered depth is mm)
};

// One marker: its colour as an OpenCV HSV box (H 0-179, S and V 0-255) and its ball radius. A box whose
// hue minimum exceeds its maximum wraps through red (e.g. H 170..5).
struct MarkerSpec {
  std::string name;  // "hand" is the hand marker; any other name is a task object ("cup", "item")
  std::array<int, 3> hsv_min{0, 0, 0};
  std::array<int, 3> hsv_max{179, 255, 255};
  double radius_m = 0.02;
};

inline constexpr const char* kHandMarker = "hand";

struct TrackingParams {
  int min_blob_px = 30;   // a smaller blob is noise or a marker almost hidden: invalid
  int min_depth_px = 10;  // fewer pixels with a depth reading: invalid
};

// What one frame shows of one marker. position_k is the marker's centre in the camera frame (m; OpenCV's
// axes: x right, y down, z forward), meaningful only when valid.
struct MarkerObservation {
  bool valid = false;
  Eigen::Vector3d position_k{0, 0, 0};
  Eigen::Vector2d centroid_px{0, 0};  // the blob's centroid (u, v), when a blob was found
  int blob_px = 0;                    // pixels of the largest blob (0: none)
  int depth_px = 0;                   // of those, pixels with a depth reading
};

// The camera-frame point at pixel (u, v) and depth z (m): X = (u - cx) z / fx, Y = (v - cy) z / fy.
Eigen::Vector3d deproject(double u, double v, double z_m, const CameraIntrinsics& intrinsics);

// The marker's centre behind the surface point seen at `surface_k`: `radius_m` further along the ray
// from the camera through that point.
Eigen::Vector3d centreBehindSurface(const Eigen::Vector3d& surface_k, double radius_m);

// Problems with the intrinsics or a marker (one line each); empty when usable.
std::vector<std::string> validateIntrinsics(const CameraIntrinsics& intrinsics);
std::vector<std::string> validateMarker(const MarkerSpec& marker);

// Tracks every marker in one frame: `rgb` 8-bit 3-channel RGB, `depth` 16-bit one-channel registered to
// it (same size). One observation per marker, in the order of `markers`.
class MarkerTracker {
 public:
  MarkerTracker(CameraIntrinsics intrinsics, std::vector<MarkerSpec> markers, TrackingParams params = {});

  std::vector<MarkerObservation> track(const cv::Mat& rgb, const cv::Mat& depth);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const std::vector<MarkerSpec>& markers() const { return markers_; }

 private:
  MarkerObservation trackOne(const MarkerSpec& marker, const cv::Mat& depth);

  CameraIntrinsics intrinsics_;
  std::vector<MarkerSpec> markers_;
  TrackingParams params_;
  // Scratch images, kept between frames so a steady stream does not allocate.
  cv::Mat hsv_, mask_, wrap_, labels_, stats_, centroids_;
  std::vector<std::uint16_t> depths_;
};

}  // namespace reachstim::camera
