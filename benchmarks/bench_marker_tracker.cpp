// Time per 640x480 frame of the colour-marker tracker (devices/camera/marker_tracking.h): HSV
// conversion, then per marker inRange, the largest blob, its median depth and the deprojection, for the
// three markers of the shipped demo recording, on its 20 frames rendered in memory (tools/marker_scene;
// no file I/O in the timing). Wall time and the thread's CPU time per frame: on a loaded machine the
// difference is time spent waiting for a core. Also the accuracy against the recording's true centres.
//
//   bench_marker_tracker [--rounds N=20]     (N x 20 frames timed)
#include "devices/camera/marker_tracking.h"
#include "tools/marker_scene/marker_scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace reachstim;
using Clock = std::chrono::steady_clock;

namespace {
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}
}  // namespace

int main(int argc, char** argv) {
  int rounds = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--rounds") == 0) {
      rounds = std::max(1, std::atoi(argv[i + 1]));
    }
  }
  const marker_scene::Sequence sequence = marker_scene::demoSequence();
  std::vector<camera::CameraFrame> frames;
  for (const auto& scene : sequence.frames) {
    frames.push_back(marker_scene::render(scene, sequence.setup.intrinsics));
  }
  camera::MarkerTracker tracker(sequence.setup.intrinsics, sequence.setup.markers);
  // Accuracy: every marker the tracker reports, against the centre it was rendered at.
  double sum_m = 0.0;
  double worst_m = 0.0;
  int valid = 0;
  int total = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto seen = tracker.track(frames[f].rgb, frames[f].depth);
    for (std::size_t m = 0; m < seen.size(); ++m) {
      ++total;
      if (!seen[m].valid) {
        continue;
      }
      for (const auto& ball : sequence.frames[f].balls) {
        if (ball.name == sequence.setup.markers[m].name) {
          const double error = (seen[m].position_k - ball.centre_k).norm();
          sum_m += error;
          worst_m = std::max(worst_m, error);
          ++valid;
        }
      }
    }
  }
  std::vector<double> ms;
  std::vector<double> cpu_ms;
  for (int r = 0; r < rounds; ++r) {
    for (const auto& frame : frames) {
      const auto start = Clock::now();
      const double cpu_start = threadCpuMs();
      const auto seen = tracker.track(frame.rgb, frame.depth);
      cpu_ms.push_back(threadCpuMs() - cpu_start);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      if (seen.size() != sequence.setup.markers.size()) {
        return 1;
      }
    }
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  const auto at = [](const std::vector<double>& v, double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  std::printf(
      "{\"frames_timed\": %zu, \"width\": %d, \"height\": %d, \"markers\": %zu,\n"
      " \"ms_per_frame\": {\"median\": %.3f, \"p95\": %.3f, \"max\": %.3f},\n"
      " \"cpu_ms_per_frame\": {\"median\": %.3f, \"p95\": %.3f, \"max\": %.3f},\n"
      " \"accuracy\": {\"valid\": %d, \"of\": %d, \"mean_error_mm\": %.2f, \"max_error_mm\": %.2f}}\n",
      ms.size(), sequence.setup.intrinsics.width, sequence.setup.intrinsics.height,
      sequence.setup.markers.size(), at(ms, 0.5), at(ms, 0.95), ms.back(), at(cpu_ms, 0.5), at(cpu_ms, 0.95),
      cpu_ms.back(), valid, total, 1000 * sum_m / std::max(valid, 1), 1000 * worst_m);
  return 0;
}
