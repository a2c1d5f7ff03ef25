#include "devices/sim/session_variation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace reachstim::sim {

SubjectParams sessionSubject(const SubjectParams& base, std::int64_t day, int earlierSessions,
                             const SessionVariation& v) {
  SubjectParams s = base;
  // One stream per person and day: the subject's own seed and name, then the day.
  std::seed_seq seeds{static_cast<std::uint32_t>(base.seed), static_cast<std::uint32_t>(base.seed >> 32),
                      static_cast<std::uint32_t>(std::hash<std::string>{}(base.name)),
                      static_cast<std::uint32_t>(day), static_cast<std::uint32_t>(day >> 32)};
  std::mt19937_64 rng(seeds);
  std::normal_distribution<double> placement(0.0, v.electrode_sd);
  std::uniform_real_distribution<double> dayFatigue(1.0 - v.fatigue_day_spread, 1.0 + v.fatigue_day_spread);
  const double trained =
      1.0 + v.training_per_session * std::clamp(earlierSessions, 0, v.training_sessions_max);
  for (MuscleParams& m : s.muscles) {
    // Electrodes a little closer or further from the motor point: the whole recruitment curve shifts.
    const double shift =
        std::clamp(std::exp(placement(rng)), 1.0 - v.electrode_limit, 1.0 + v.electrode_limit);
    m.recruitment_threshold_uC *= shift;
    m.recruitment_saturation_uC *= shift;
    m.fatigue_time_s *= dayFatigue(rng) * trained;
    m.max_torque_Nm *= trained;
  }
  // The camera is set up again each session, with its depth calibration off by a new small error.
  std::uniform_real_distribution<double> depth(-kDepthScaleErrorMax, kDepthScaleErrorMax);
  s.sensors.tracker_depth_scale_error = depth(rng);
  finalizeSubject(s);
  return s;
}

}  // namespace reachstim::sim
