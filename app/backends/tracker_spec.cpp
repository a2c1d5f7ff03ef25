#include "app/backends/tracker_spec.h"

#include "app/backends/adopt_device.h"
#include "devices/camera/camera_files.h"
#include "devices/camera/camera_tracker.h"
#include "devices/camera/kinect1_source.h"
#include "devices/camera/replay_source.h"

#include <filesystem>
#include <memory>

namespace reachstim::backends {

namespace {

constexpr std::string_view kReplay = "replay:";
constexpr std::string_view kKinect = "kinect1";
constexpr int kFirstFrameMs = 3000;  // a Kinect delivers its first frames within about a second

bool startsWith(const std::string& text, std::string_view prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// kinect1's set-up: DIR/markers.json and DIR/intrinsics.json where they exist, else the defaults.
Result<camera::CameraSetup> kinectSetup(const std::string& dir) {
  camera::CameraSetup setup{camera::CameraIntrinsics{}, camera::defaultMarkers()};
  if (dir.empty()) {
    return setup;
  }
  if (!std::filesystem::is_directory(dir)) {
    return Error{"kinect1: " + dir + " is not a folder (kinect1:DIR with markers.json, intrinsics.json)"};
  }
  const std::filesystem::path root(dir);
  if (std::filesystem::exists(root / "markers.json")) {
    auto markers = camera::readMarkersFile((root / "markers.json").string());
    if (!markers) {
      return Error{markers.error()};
    }
    setup.markers = *markers;
  }
  if (std::filesystem::exists(root / "intrinsics.json")) {
    auto intrinsics = camera::readIntrinsicsFile((root / "intrinsics.json").string());
    if (!intrinsics) {
      return Error{intrinsics.error()};
    }
    setup.intrinsics = *intrinsics;
  }
  return setup;
}

Result<std::unique_ptr<camera::CameraTracker>> openCamera(const std::string& text) {
  auto spec = parseTrackerSpec(text);
  if (!spec) {
    return Error{spec.error()};
  }
  if (spec->kind == "replay") {
    auto folder = camera::ReplayFolder::open(spec->dir);
    if (!folder) {
      return Error{folder.error()};
    }
    camera::CameraSetup setup = folder->setup();
    return std::make_unique<camera::CameraTracker>(
        std::make_unique<camera::ReplaySource>(std::move(folder.value())), std::move(setup));
  }
  auto setup = kinectSetup(spec->dir);
  if (!setup) {
    return Error{setup.error()};
  }
  auto source = camera::Kinect1Source::open();
  if (!source) {
    return Error{source.error()};
  }
  return std::make_unique<camera::CameraTracker>(std::move(source.value()), std::move(setup.value()));
}

}  // namespace

std::vector<std::string> knownTrackerSpecs() {
  return {"kinect1[:DIR]", "replay:DIR"};
}

Result<TrackerSpec> parseTrackerSpec(const std::string& spec) {
  if (startsWith(spec, kReplay)) {
    if (spec.size() == kReplay.size()) {
      return Error{"tracker '" + spec + "': no folder (replay:DIR)"};
    }
    return TrackerSpec{"replay", spec.substr(kReplay.size())};
  }
  if (spec == kKinect) {
    return TrackerSpec{"kinect1", ""};
  }
  if (startsWith(spec, std::string(kKinect) + ":")) {
    return TrackerSpec{"kinect1", spec.substr(kKinect.size() + 1)};
  }
  std::string known;
  for (const auto& name : knownTrackerSpecs()) {
    known += (known.empty() ? "" : ", ") + name;
  }
  return Error{"unknown tracker '" + spec + "' (known: " + known + ")"};
}

Result<bedside::Backends> withTracker(Result<bedside::Backends> bundle, const std::string& spec) {
  if (spec.empty() || !bundle) {
    return bundle;
  }
  auto opened = openCamera(spec);
  if (!opened) {
    return Error{opened.error()};
  }
  // Opened means seeing: the task asks where its objects are as soon as it loads.
  if (!opened.value()->waitForFirstFrame(kFirstFrameMs)) {
    const camera::CameraStatus status = opened.value()->status();
    return Error{"tracker '" + spec + "': " +
                 (status.running ? "no camera frame within " + std::to_string(kFirstFrameMs / 1000) + " s"
                                 : status.failure)};
  }
  bedside::Backends replaced = bundle.value();
  camera::CameraTracker* tracker = adoptDevice(replaced, std::move(opened.value()));
  replaced.tracker = tracker;
  replaced.objects = tracker;
  replaced.camera = tracker;
  replaced.reporters[static_cast<std::size_t>(bedside::DeviceRole::Tracker)] = [tracker] {
    const camera::CameraStatus status = tracker->status();
    return bedside::DeviceReport{"camera", "", status.running,
                                 status.running ? tracker->description() : status.failure};
  };
  replaced.description += "; tracker: " + tracker->description();
  return replaced;
}

}  // namespace reachstim::backends
