#include "tools/marker_scene/marker_scene.h"

#include "devices/camera/camera_files.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace reachstim::marker_scene {

namespace {

constexpr double kTableY_m = 0.30;  // the table top 30 cm below the optical axis (y points down)
constexpr double kWallZ_m = 1.6;

// The distance along ray d (d.z = 1, so it is the depth) to ball b's near surface; infinity on a miss.
double hitBall(const Eigen::Vector3d& d, const Ball& b) {
  const double a = d.squaredNorm();
  const double half_b = d.dot(b.centre_k);
  const double c = b.centre_k.squaredNorm() - b.radius_m * b.radius_m;
  const double disc = half_b * half_b - a * c;
  if (disc < 0) {
    return std::numeric_limits<double>::infinity();
  }
  const double t = (half_b - std::sqrt(disc)) / a;
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

camera::CameraFrame render(const Scene& scene, const camera::CameraIntrinsics& c) {
  camera::CameraFrame frame;
  frame.rgb.create(c.height, c.width, CV_8UC3);
  frame.depth.create(c.height, c.width, CV_16UC1);
  std::mt19937_64 rng(scene.seed);
  std::normal_distribution<double> noise(0.0, scene.depth_noise_m);
  for (int v = 0; v < c.height; ++v) {
    auto* rgb = frame.rgb.ptr<cv::Vec3b>(v);
    auto* depth = frame.depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      // The background: the table below the axis, else the wall.
      double z = kWallZ_m;
      cv::Vec3b colour(150, 150, 150);
      if (d.y() > 0 && kTableY_m / d.y() < z) {
        z = kTableY_m / d.y();
        colour = cv::Vec3b(172, 162, 150);
      }
      bool onBall = false;
      for (const Occluder& o : scene.occluders) {
        const double x = d.x() * o.z_m;
        const double y = d.y() * o.z_m;
        if (o.z_m < z && x >= o.min_xy_m.x() && x <= o.max_xy_m.x() && y >= o.min_xy_m.y() &&
            y <= o.max_xy_m.y()) {
          z = o.z_m;
          colour = cv::Vec3b(118, 118, 118);
        }
      }
      for (const Ball& b : scene.balls) {
        const double t = hitBall(d, b);
        if (t < z) {
          z = t;
          const Eigen::Vector3d normal = (t * d - b.centre_k) / b.radius_m;
          const double shade = 0.55 + 0.45 * std::max(0.0, normal.dot(-d.normalized()));
          colour = cv::Vec3b(static_cast<std::uint8_t>(b.rgb[0] * shade),
                             static_cast<std::uint8_t>(b.rgb[1] * shade),
                             static_cast<std::uint8_t>(b.rgb[2] * shade));
          onBall = true;
        }
      }
      rgb[u] = colour;
      const double z_units = (z + (onBall ? noise(rng) : 0.0)) / c.depth_scale_m;
      depth[u] = static_cast<std::uint16_t>(std::clamp(std::lround(z_units), 0L, 65535L));
    }
  }
  for (const cv::Rect& hole : scene.depth_holes) {
    frame.depth(hole & cv::Rect(0, 0, c.width, c.height)).setTo(0);
  }
  return frame;
}

std::array<std::uint8_t, 3> markerColour(const std::string& name) {
  if (name == "cup") {
    return {40, 170, 60};
  }
  if (name == "item") {
    return {40, 90, 210};
  }
  return {210, 40, 40};  // the hand's red
}

Sequence demoSequence() {
  Sequence s;
  s.setup.markers = camera::defaultMarkers();
  const camera::CameraIntrinsics& c = s.setup.intrinsics;
  const auto radius = [&](const std::string& name) {
    for (const auto& m : s.setup.markers) {
      if (m.name == name) {
        return m.radius_m;
      }
    }
    return 0.02;
  };
  // Where a ball of radius r centred at (x, z) rests on the table.
  const auto onTable = [&](const std::string& name, double x, double z) {
    return Ball{name, {x, kTableY_m - radius(name), z}, radius(name), markerColour(name)};
  };
  const int count = 20;
  for (int i = 0; i < count; ++i) {
    const double f = i / static_cast<double>(count - 1);
    Scene scene;
    scene.seed = static_cast<std::uint64_t>(i + 1);
    Ball hand{camera::kHandMarker,
              {-0.18 + 0.30 * f, 0.08 - 0.06 * f, 0.95 - 0.15 * f},
              radius("hand"),
              markerColour("hand")};
    scene.balls = {hand, onTable("cup", 0.14, 1.05), onTable("item", -0.10, 0.90)};
    // The hand ball's image, for the holes: its centre and its radius in pixels.
    const double u = c.fx * hand.centre_k.x() / hand.centre_k.z() + c.cx;
    const double v = c.fy * hand.centre_k.y() / hand.centre_k.z() + c.cy;
    const int r_px = static_cast<int>(std::ceil(c.fx * hand.radius_m / hand.centre_k.z())) + 2;
    if (i == 6 || i == 7) {  // a grey box between the camera and the hand
      const double z = 0.5;
      const Eigen::Vector2d at(hand.centre_k.x() * z / hand.centre_k.z(),
                               hand.centre_k.y() * z / hand.centre_k.z());
      scene.occluders.push_back({at - Eigen::Vector2d(0.04, 0.04), at + Eigen::Vector2d(0.04, 0.04), z});
    }
    if (i == 10 || i == 11) {  // the left half of the hand ball without depth
      scene.depth_holes.emplace_back(static_cast<int>(u) - r_px, static_cast<int>(v) - r_px, r_px, 2 * r_px);
    }
    if (i == 14) {  // all of it
      scene.depth_holes.emplace_back(static_cast<int>(u) - r_px, static_cast<int>(v) - r_px, 2 * r_px,
                                     2 * r_px);
    }
    s.frames.push_back(scene);
  }
  return s;
}

Result<bool> writeSequence(const Sequence& sequence, const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return Error{dir + ": cannot be created (" + error.message() + ")"};
  }
  const std::filesystem::path root(dir);
  std::ofstream frames(root / "frames.csv");
  std::ofstream truth(root / "truth.csv");
  std::ofstream(root / "intrinsics.json") << camera::intrinsicsJson(sequence.setup.intrinsics);
  std::ofstream(root / "markers.json") << camera::markersJson(sequence.setup.markers);
  frames << "frame,time_s,color,depth\n";
  truth << "frame,time_s,marker,visible,x_k,y_k,z_k\n";
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const Scene& scene = sequence.frames[i];
    const camera::CameraFrame frame = render(scene, sequence.setup.intrinsics);
    char colorName[32];
    char depthName[32];
    std::snprintf(colorName, sizeof colorName, "color_%03zu.png", i);
    std::snprintf(depthName, sizeof depthName, "depth_%03zu.png", i);
    cv::Mat bgr;
    cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);  // imwrite takes OpenCV's BGR order
    if (!cv::imwrite((root / colorName).string(), bgr) ||
        !cv::imwrite((root / depthName).string(), frame.depth)) {
      return Error{dir + ": the images of frame " + std::to_string(i) + " could not be written"};
    }
    char time[32];
    std::snprintf(time, sizeof time, "%.4f", static_cast<double>(i) * sequence.period_s);
    frames << i << ',' << time << ',' << colorName << ',' << depthName << '\n';
    for (const Ball& b : scene.balls) {
      // Hidden when an occluder in front covers the ray through its centre.
      bool visible = true;
      for (const Occluder& o : scene.occluders) {
        const Eigen::Vector2d at = b.centre_k.head<2>() * o.z_m / b.centre_k.z();
        visible = visible && !(o.z_m < b.centre_k.z() && (at.array() >= o.min_xy_m.array()).all() &&
                               (at.array() <= o.max_xy_m.array()).all());
      }
      char row[160];
      std::snprintf(row, sizeof row, "%zu,%s,%s,%d,%.5f,%.5f,%.5f\n", i, time, b.name.c_str(),
                    visible ? 1 : 0, b.centre_k.x(), b.centre_k.y(), b.centre_k.z());
      truth << row;
    }
  }
  frames.close();
  truth.close();
  if (!frames || !truth) {
    return Error{dir + ": frames.csv or truth.csv could not be written"};
  }
  return true;
}

}  // namespace reachstim::marker_scene
