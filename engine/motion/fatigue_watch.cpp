#include "engine/motion/fatigue_watch.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

namespace {

// The angle at k predicted from the measured angles up to k - horizon and the charges, by eq. (7) on
// differences (dy(i) = -a1 dy(i-1) - a2 dy(i-2) + b0 du(i-d)), minus the measured angle. u(b) and y(b) are
// the samples b ticks before k.
template <class InputAt, class OutputAt>
double predictionError(const identification::ArxModel& m, int horizon, InputAt u, OutputAt y) {
  double d1 = y(horizon) - y(horizon + 1);  // dy one and two samples before the predicted stretch
  double d2 = y(horizon + 1) - y(horizon + 2);
  double predicted = y(horizon);
  for (int b = horizon - 1; b >= 0; --b) {
    const double d = -m.a1 * d1 - m.a2 * d2 + m.b0 * (u(b + m.delay) - u(b + m.delay + 1));
    predicted += d;
    d2 = d1;
    d1 = d;
  }
  return y(0) - predicted;
}

}  // namespace

double predictionErrorRms(const identification::ArxModel& model, int horizon,
                          const std::vector<double>& charges_uC, const std::vector<double>& angles_rad) {
  const int n = static_cast<int>(std::min(charges_uC.size(), angles_rad.size()));
  horizon = std::clamp(horizon, 1, FatigueWatch::kMaxHorizon);
  const int first = std::max(horizon + 2, horizon + model.delay);
  double sum = 0.0;
  int count = 0;
  for (int k = first; k < n; ++k) {
    const double e = predictionError(
        model, horizon, [&](int back) { return charges_uC[static_cast<std::size_t>(k - back)]; },
        [&](int back) { return angles_rad[static_cast<std::size_t>(k - back)]; });
    sum += e * e;
    ++count;
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

void FatigueWatch::configure(const StimulationCalibration& stimulation,
                             const identification::ArxModel& shoulder, double baseline_rad,
                             const FatigueWatchConfig& config) {
  config_ = config;
  stimulation_ = stimulation;
  model_ = shoulder;
  model_.delay = std::clamp(model_.delay, 1, identification::kMaxDelay);
  horizon_ = std::clamp(config.prediction_horizon_samples, 1, kMaxHorizon);
  baseline_rad_ = baseline_rad;
  endMovement(-1);
}

void FatigueWatch::sample(const MuscleArray& charges_uC, double shoulderAngle_rad, bool shoulderActive) {
  const auto slot = static_cast<std::size_t>(windowCount_ % kWindow);
  ++windowCount_;
  for (std::size_t m = 0; m < kMuscleCount; ++m) {
    const double q = std::isfinite(charges_uC[m]) ? charges_uC[m] : 0.0;
    windowSum_[m] += q - window_[m][slot];
    window_[m][slot] = q;
    if (windowCount_ >= kWindow) {
      needed_[m] = std::max(needed_[m], windowSum_[m] / kWindow);
    }
  }
  if (!shoulderActive || !std::isfinite(shoulderAngle_rad)) {
    run_ = 0;
    return;
  }
  const auto at = static_cast<std::size_t>(run_ % kHistory);
  u_[at] = charges_uC[index(Muscle::DeltoidMedial)];
  y_[at] = shoulderAngle_rad;
  ++run_;
  if (run_ < std::max(horizon_ + 3, horizon_ + model_.delay + 1)) {
    return;
  }
  const auto back = [&](const std::array<double, kHistory>& v) {
    return [&, this](int b) { return v[static_cast<std::size_t>((run_ - 1 - b) % kHistory)]; };
  };
  const double e = predictionError(model_, horizon_, back(u_), back(y_));
  errorSquares_ += e * e;
  ++errorCount_;
}

FatigueVerdict FatigueWatch::endMovement(int movement) {
  FatigueVerdict v;
  const bool known = movement >= 0 && movement < FatigueBaseline::kMaxMovements;
  for (Muscle m : kAllMuscles) {
    const std::size_t i = index(m);
    const double max = muscle(stimulation_, m).max_uC;
    if (needed_[i] <= 0.0 || max <= 0.0 || !known) {
      continue;
    }
    double& first = baseline_.first_needed_uC[static_cast<std::size_t>(movement)][i];
    if (first <= 0.0) {
      first = needed_[i];
    }
    v.headroom[i] = 1.0 - needed_[i] / max;
    v.growth[i] = needed_[i] / first - 1.0;
    v.low_headroom[i] = v.headroom[i] < config_.min_headroom && v.growth[i] > config_.min_growth;
  }
  if (errorCount_ >= config_.min_shoulder_samples && baseline_rad_ > 0.0) {
    v.error_ratio = std::sqrt(errorSquares_ / errorCount_) / baseline_rad_;
    v.model_drift = v.error_ratio > config_.max_error_ratio;
  }
  window_ = {};
  windowSum_ = {};
  needed_ = {};
  windowCount_ = 0;
  run_ = 0;
  errorSquares_ = 0.0;
  errorCount_ = 0;
  return v;
}

}  // namespace reachstim::motion
