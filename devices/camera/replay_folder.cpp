#include "devices/camera/replay_folder.h"

#include "devices/camera/camera_files.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace reachstim::camera {

namespace {

std::vector<std::string> splitCsvLine(std::string line) {
  if (!line.empty() && line.back() == '\r') {
    line.pop_back();
  }
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    cells.emplace_back();
  }
  return cells;
}

template <typename T>
bool parseNumber(const std::string& text, T* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc{} && end == text.data() + text.size();
}

Result<std::vector<ReplayEntry>> readFramesCsv(const std::filesystem::path& dir) {
  const std::string path = (dir / "frames.csv").string();
  std::ifstream in(path);
  if (!in) {
    return Error{path + ": cannot be read"};
  }
  std::string line;
  if (!std::getline(in, line) ||
      splitCsvLine(line) != std::vector<std::string>{"frame", "time_s", "color", "depth"}) {
    return Error{path + ": the header must be frame,time_s,color,depth"};
  }
  std::vector<ReplayEntry> entries;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") {
      continue;
    }
    const auto cells = splitCsvLine(line);
    const std::string at = path + ": line " + std::to_string(row) + ": ";
    ReplayEntry e;
    if (cells.size() != 4 || !parseNumber(cells[0], &e.frame) || !parseNumber(cells[1], &e.time_s) ||
        !std::isfinite(e.time_s) || cells[2].empty() || cells[3].empty()) {
      return Error{at + "must be FRAME,TIME_S,COLOR.png,DEPTH.png"};
    }
    if (!entries.empty() && e.time_s < entries.back().time_s) {
      return Error{at + "time_s goes backwards"};
    }
    e.color_path = (dir / cells[2]).string();
    e.depth_path = (dir / cells[3]).string();
    for (const std::string* file : {&e.color_path, &e.depth_path}) {
      if (!std::filesystem::is_regular_file(*file)) {
        return Error{at + "the image " + *file + " does not exist"};
      }
    }
    entries.push_back(e);
  }
  if (entries.empty()) {
    return Error{path + ": lists no frames"};
  }
  return entries;
}

}  // namespace

Result<ReplayFolder> ReplayFolder::open(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) {
    return Error{"replay folder " + dir + ": not a folder"};
  }
  const std::filesystem::path root(dir);
  auto intrinsics = readIntrinsicsFile((root / "intrinsics.json").string());
  if (!intrinsics) {
    return Error{intrinsics.error()};
  }
  auto markers = readMarkersFile((root / "markers.json").string());
  if (!markers) {
    return Error{markers.error()};
  }
  auto entries = readFramesCsv(root);
  if (!entries) {
    return Error{entries.error()};
  }
  ReplayFolder folder;
  folder.dir_ = dir;
  folder.setup_ = {*intrinsics, *markers};
  folder.entries_ = std::move(entries.value());
  return folder;
}

Result<CameraFrame> ReplayFolder::readFrame(std::size_t i) const {
  const ReplayEntry& e = entries_.at(i);
  const cv::Size size(setup_.intrinsics.width, setup_.intrinsics.height);
  CameraFrame frame;
  frame.index = e.frame;
  frame.time_s = e.time_s;
  const cv::Mat bgr = cv::imread(e.color_path, cv::IMREAD_UNCHANGED);
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    return Error{e.color_path + ": " + (bgr.empty() ? "not a readable image" : "not an 8-bit RGB image")};
  }
  cv::cvtColor(bgr, frame.rgb, cv::COLOR_BGR2RGB);  // imread gives OpenCV's BGR order
  frame.depth = cv::imread(e.depth_path, cv::IMREAD_UNCHANGED);
  if (frame.depth.empty() || frame.depth.type() != CV_16UC1) {
    return Error{e.depth_path + ": " +
                 (frame.depth.empty() ? "not a readable image" : "not a 16-bit one-channel image")};
  }
  if (frame.rgb.size() != size || frame.depth.size() != size) {
    return Error{e.color_path + ": the colour and depth images must be " + std::to_string(size.width) + "x" +
                 std::to_string(size.height) + " (intrinsics.json)"};
  }
  return frame;
}

}  // namespace reachstim::camera
