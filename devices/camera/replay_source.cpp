#include "devices/camera/replay_source.h"

#include <thread>

namespace reachstim::camera {

ReplaySource::ReplaySource(ReplayFolder folder) : folder_(std::move(folder)) {
  const auto& e = folder_.entries();
  const double span_s = e.back().time_s - e.front().time_s;
  const double period_s = e.size() > 1 ? span_s / static_cast<double>(e.size() - 1) : 1.0 / 30.0;
  round_s_ = span_s + (period_s > 0 ? period_s : 1.0 / 30.0);
}

Result<bool> ReplaySource::next(CameraFrame* frame, int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto now = Clock::now();
  if (!started_) {
    start_ = now;
    started_ = true;
  }
  const auto& entries = folder_.entries();
  const double recorded_s = entries[next_].time_s - entries.front().time_s + round_ * round_s_;
  const auto due =
      start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(recorded_s));
  if (due > now + std::chrono::milliseconds(timeout_ms)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return false;
  }
  std::this_thread::sleep_until(due);
  auto read = folder_.readFrame(next_);
  if (!read) {
    return Error{read.error()};
  }
  *frame = std::move(read.value());
  frame->time_s = entries.front().time_s + recorded_s;
  if (++next_ == entries.size()) {
    next_ = 0;
    ++round_;
  }
  return true;
}

}  // namespace reachstim::camera
