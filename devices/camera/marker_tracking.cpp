#include "devices/camera/marker_tracking.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace reachstim::camera {

Eigen::Vector3d deproject(double u, double v, double z_m, const CameraIntrinsics& intrinsics) {
  return {(u - intrinsics.cx) * z_m / intrinsics.fx, (v - intrinsics.cy) * z_m / intrinsics.fy, z_m};
}

Eigen::Vector3d centreBehindSurface(const Eigen::Vector3d& surface_k, double radius_m) {
  return surface_k + radius_m * surface_k.normalized();
}

std::vector<std::string> validateIntrinsics(const CameraIntrinsics& c) {
  std::vector<std::string> problems;
  if (c.width <= 0 || c.height <= 0) {
    problems.push_back("width and height must be positive");
  }
  if (!(c.fx > 0) || !(c.fy > 0) || !std::isfinite(c.fx) || !std::isfinite(c.fy)) {
    problems.push_back("fx and fy must be positive focal lengths in pixels");
  }
  if (!std::isfinite(c.cx) || !std::isfinite(c.cy)) {
    problems.push_back("cx and cy must be finite");
  }
  if (!(c.depth_scale_m > 0) || !std::isfinite(c.depth_scale_m)) {
    problems.push_back("depth_scale_m must be a positive number of metres per depth unit");
  }
  return problems;
}

std::vector<std::string> validateMarker(const MarkerSpec& m) {
  std::vector<std::string> problems;
  const std::string who = "marker '" + m.name + "': ";
  if (m.name.empty()) {
    problems.push_back("a marker has no name");
  }
  const int top[3] = {179, 255, 255};
  for (int i = 0; i < 3; ++i) {
    if (m.hsv_min[i] < 0 || m.hsv_min[i] > top[i] || m.hsv_max[i] < 0 || m.hsv_max[i] > top[i]) {
      problems.push_back(who + "HSV bounds must lie in H 0-179, S 0-255, V 0-255");
      break;
    }
  }
  if (m.hsv_min[1] > m.hsv_max[1] || m.hsv_min[2] > m.hsv_max[2]) {
    problems.push_back(who + "the S and V minimum must not exceed the maximum");
  }
  if (!(m.radius_m >= 0) || !std::isfinite(m.radius_m)) {
    problems.push_back(who + "radius_m must be a non-negative number of metres");
  }
  return problems;
}

MarkerTracker::MarkerTracker(CameraIntrinsics intrinsics, std::vector<MarkerSpec> markers,
                             TrackingParams params)
    : intrinsics_(intrinsics), markers_(std::move(markers)), params_(params) {}

std::vector<MarkerObservation> MarkerTracker::track(const cv::Mat& rgb, const cv::Mat& depth) {
  CV_Assert(rgb.type() == CV_8UC3 && depth.type() == CV_16UC1 && rgb.size() == depth.size());
  cv::cvtColor(rgb, hsv_, cv::COLOR_RGB2HSV);  // 8-bit: H 0-179
  std::vector<MarkerObservation> seen;
  seen.reserve(markers_.size());
  for (const MarkerSpec& marker : markers_) {
    seen.push_back(trackOne(marker, depth));
  }
  return seen;
}

MarkerObservation MarkerTracker::trackOne(const MarkerSpec& marker, const cv::Mat& depth) {
  const auto& lo = marker.hsv_min;
  const auto& hi = marker.hsv_max;
  if (lo[0] <= hi[0]) {
    cv::inRange(hsv_, cv::Scalar(lo[0], lo[1], lo[2]), cv::Scalar(hi[0], hi[1], hi[2]), mask_);
  } else {  // the hue box wraps through red: [min, 179] or [0, max]
    cv::inRange(hsv_, cv::Scalar(lo[0], lo[1], lo[2]), cv::Scalar(179, hi[1], hi[2]), mask_);
    cv::inRange(hsv_, cv::Scalar(0, lo[1], lo[2]), cv::Scalar(hi[0], hi[1], hi[2]), wrap_);
    cv::bitwise_or(mask_, wrap_, mask_);
  }
  MarkerObservation seen;
  const int count = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);
  int best = 0;
  for (int label = 1; label < count; ++label) {
    if (best == 0 || stats_.at<int>(label, cv::CC_STAT_AREA) > stats_.at<int>(best, cv::CC_STAT_AREA)) {
      best = label;
    }
  }
  if (best == 0) {
    return seen;
  }
  seen.blob_px = stats_.at<int>(best, cv::CC_STAT_AREA);
  seen.centroid_px = {centroids_.at<double>(best, 0), centroids_.at<double>(best, 1)};
  if (seen.blob_px < params_.min_blob_px) {
    return seen;
  }
  // The blob's depth readings, from its bounding box only.
  const int left = stats_.at<int>(best, cv::CC_STAT_LEFT);
  const int top = stats_.at<int>(best, cv::CC_STAT_TOP);
  const int right = left + stats_.at<int>(best, cv::CC_STAT_WIDTH);
  const int bottom = top + stats_.at<int>(best, cv::CC_STAT_HEIGHT);
  depths_.clear();
  for (int v = top; v < bottom; ++v) {
    const int* label = labels_.ptr<int>(v);
    const std::uint16_t* z = depth.ptr<std::uint16_t>(v);
    for (int u = left; u < right; ++u) {
      if (label[u] == best && z[u] != 0) {
        depths_.push_back(z[u]);
      }
    }
  }
  seen.depth_px = static_cast<int>(depths_.size());
  if (seen.depth_px < params_.min_depth_px) {
    return seen;
  }
  const auto middle = depths_.begin() + static_cast<std::ptrdiff_t>(depths_.size() / 2);
  std::nth_element(depths_.begin(), middle, depths_.end());
  const double z_m = *middle * intrinsics_.depth_scale_m;
  const Eigen::Vector3d surface = deproject(seen.centroid_px.x(), seen.centroid_px.y(), z_m, intrinsics_);
  seen.position_k = centreBehindSurface(surface, marker.radius_m);
  seen.valid = true;
  return seen;
}

}  // namespace reachstim::camera
