#include "engine/gaze/fixation_detector.h"

#include <algorithm>
#include <cmath>

namespace reachstim::gaze {

namespace {
// Sample times are sums of periods; a dwell of 1 s must not miss the sample stamped 1 s by 1e-16.
constexpr double kTimeTolerance_s = 1e-6;
}  // namespace

FixationDetector::FixationDetector(const FixationSettings& settings) : settings_(settings) {}

void FixationDetector::setSettings(const FixationSettings& settings) {
  settings_ = settings;
  reset();
}

void FixationDetector::reset() {
  active_ = false;
  reported_ = false;
  count_ = 0;
}

void FixationDetector::restartAt(const GazeSample& sample) {
  active_ = true;
  reported_ = false;
  start_s_ = sample.time_s;
  last_valid_s_ = sample.time_s;
  min_x_ = max_x_ = sample.x;
  min_y_ = max_y_ = sample.y;
  sum_x_ = sample.x;
  sum_y_ = sample.y;
  count_ = 1;
}

double FixationDetector::dispersionWith(double x, double y) const {
  return (std::max(max_x_, x) - std::min(min_x_, x)) + (std::max(max_y_, y) - std::min(min_y_, y));
}

std::optional<Fixation> FixationDetector::add(const GazeSample& sample) {
  if (!std::isfinite(sample.time_s)) {
    return std::nullopt;
  }
  if (any_time_ && sample.time_s < last_time_s_) {
    reset();  // a clock that jumps back cannot measure a dwell
  }
  any_time_ = true;
  last_time_s_ = sample.time_s;

  const bool valid = sample.valid && std::isfinite(sample.x) && std::isfinite(sample.y);
  if (active_ && sample.time_s - last_valid_s_ > settings_.max_gap_s) {
    reset();  // eyes closed or looked away for longer than a blink
  }
  if (!valid) {
    return std::nullopt;
  }
  if (!active_ || dispersionWith(sample.x, sample.y) > settings_.dispersion) {
    restartAt(sample);
  } else {
    min_x_ = std::min(min_x_, sample.x);
    max_x_ = std::max(max_x_, sample.x);
    min_y_ = std::min(min_y_, sample.y);
    max_y_ = std::max(max_y_, sample.y);
    sum_x_ += sample.x;
    sum_y_ += sample.y;
    ++count_;
    last_valid_s_ = sample.time_s;
  }
  if (reported_ || last_valid_s_ - start_s_ + kTimeTolerance_s < settings_.dwell_s) {
    return std::nullopt;
  }
  reported_ = true;
  return candidate();
}

std::optional<Fixation> FixationDetector::candidate() const {
  if (!active_ || count_ == 0) {
    return std::nullopt;
  }
  const double n = static_cast<double>(count_);
  return Fixation{sum_x_ / n, sum_y_ / n, start_s_, last_valid_s_ - start_s_};
}

}  // namespace reachstim::gaze
