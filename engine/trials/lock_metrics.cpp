#include "engine/trials/lock_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace reachstim::trials {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kTimeSlack_s = 1e-6;  // start_s / end_s are sample times; allow for rounding

}  // namespace

MovementLocks movementLocks(const TrialRecord& trial, const MovementResult& movement) {
  MovementLocks locks;
  const auto& s = trial.samples;
  const auto inside = [&](std::size_t k) {
    return s[k].time_s >= movement.start_s - kTimeSlack_s && s[k].time_s <= movement.end_s + kTimeSlack_s;
  };
  for (std::size_t j = 0; j < kJointCount; ++j) {
    JointLock& lock = locks[j];
    std::size_t k = 1;
    for (; k < s.size(); ++k) {
      if (inside(k) && s[k].brakes_locked[j] && !s[k - 1].brakes_locked[j]) {
        break;
      }
    }
    if (k >= s.size()) {
      continue;
    }
    const double dt = s[k].time_s - s[k - 1].time_s;
    if (!(dt > 0.0) || !std::isfinite(s[k].angles[j]) || !std::isfinite(s[k - 1].angles[j])) {
      continue;  // no speed can be taken from these two samples
    }
    lock.locked = true;
    lock.time_s = s[k].time_s;
    lock.speed_deg_s = std::abs(s[k].angles[j] - s[k - 1].angles[j]) / dt * kDeg;
    for (std::size_t i = k; i < s.size() && inside(i) && s[i].brakes_locked[j]; ++i) {
      if (std::isfinite(s[i].angles[j])) {
        lock.slide_deg = std::max(lock.slide_deg, std::abs(s[i].angles[j] - s[k].angles[j]) * kDeg);
      }
    }
  }
  return locks;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (rank - static_cast<double>(below)) * (values[above] - values[below]);
}

void LockCollector::add(const TrialRecord& trial) {
  for (const auto& m : trial.movements) {
    const MovementLocks locks = movementLocks(trial, m);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (locks[j].locked) {
        speeds_deg_s_[j].push_back(locks[j].speed_deg_s);
        slides_deg_[j].push_back(locks[j].slide_deg);
      }
    }
  }
}

std::array<LockSummary, kJointCount> LockCollector::summary() const {
  std::array<LockSummary, kJointCount> out;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    out[j].count = static_cast<int>(speeds_deg_s_[j].size());
    out[j].speed_median_deg_s = quantile(speeds_deg_s_[j], 0.5);
    out[j].speed_p95_deg_s = quantile(speeds_deg_s_[j], 0.95);
    out[j].slide_median_deg = quantile(slides_deg_[j], 0.5);
    out[j].slide_p95_deg = quantile(slides_deg_[j], 0.95);
  }
  return out;
}

std::array<LockSummary, kJointCount> summarizeLocks(const std::vector<TrialRecord>& trials) {
  LockCollector collector;
  for (const auto& trial : trials) {
    collector.add(trial);
  }
  return collector.summary();
}

}  // namespace reachstim::trials
