#include "engine/trials/trial_statistics.h"

#include <algorithm>
#include <cmath>

namespace reachstim::trials {

namespace {

bool selected(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

double sampleSd(const std::vector<double>& values, double mean) {
  if (values.size() < 2) {
    return 0.0;
  }
  double sum = 0.0;
  for (double v : values) {
    sum += (v - mean) * (v - mean);
  }
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

}  // namespace

ErrorSummary summarizeErrors(const std::vector<TrialRecord>& trials, ErrorSource source,
                             const std::vector<std::string>& names) {
  std::vector<Eigen::Vector3d> errors;
  for (const auto& trial : trials) {
    for (const auto& m : trial.movements) {
      if (!selected(names, m.name)) {
        continue;
      }
      if (source == ErrorSource::Tracker && !m.tracker_valid) {
        continue;
      }
      errors.push_back((source == ErrorSource::Exoskeleton ? m.exo_g : m.tracker_g) - m.target_g);
    }
  }
  ErrorSummary s;
  s.count = static_cast<int>(errors.size());
  if (errors.empty()) {
    return s;
  }
  for (const auto& e : errors) {
    s.mean += e;
    s.mean_distance_m += e.norm();
  }
  s.mean /= s.count;
  s.mean_distance_m /= s.count;
  s.mean_norm_m = s.mean.norm();
  if (s.count > 1) {
    for (const auto& e : errors) {
      s.sd += (e - s.mean).cwiseAbs2();
    }
    s.sd = (s.sd / (s.count - 1)).cwiseSqrt();
  }
  return s;
}

DurationSummary summarizeDurations(const std::vector<TrialRecord>& trials) {
  DurationSummary d;
  std::vector<std::vector<double>> perMovement;
  std::vector<double> totals;
  for (const auto& trial : trials) {
    double total = 0.0;
    for (const auto& m : trial.movements) {
      auto it = std::find(d.movements.begin(), d.movements.end(), m.name);
      if (it == d.movements.end()) {
        d.movements.push_back(m.name);
        perMovement.emplace_back();
        it = d.movements.end() - 1;
      }
      perMovement[static_cast<std::size_t>(it - d.movements.begin())].push_back(m.active_s);
      total += m.active_s;
    }
    totals.push_back(total);
  }
  for (const auto& values : perMovement) {
    double mean = 0.0;
    for (double v : values) {
      mean += v;
    }
    mean /= static_cast<double>(values.size());
    d.mean_s.push_back(mean);
    d.sd_s.push_back(sampleSd(values, mean));
  }
  if (!totals.empty()) {
    for (double t : totals) {
      d.total_mean_s += t;
    }
    d.total_mean_s /= static_cast<double>(totals.size());
    d.total_sd_s = sampleSd(totals, d.total_mean_s);
  }
  return d;
}

}  // namespace reachstim::trials
