#include "app/cli/soak_check.h"

#include "app/bedside/fault_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace reachstim::cli {

namespace {

constexpr double kTimeEpsilon_s = 1e-6;  // the tick clock is a sum of 0.04 s steps

bool safeRow(const TelemetryRecord& row) {
  return std::all_of(row.charge_uC.begin(), row.charge_uC.end(), [](double q) { return q == 0.0; }) &&
         std::all_of(row.brakes_locked.begin(), row.brakes_locked.end(), [](bool locked) { return locked; });
}

// docs/SAFETY.md "Faults from the command line": the row one tick after the tick the fault acts from (for
// brake_open the first tick its brake is told to hold) and every row after it are safe.
bool safeAfter(const std::vector<TelemetryRecord>& rows, const FaultSpec& fault) {
  std::size_t from = 0;
  while (from < rows.size() && rows[from].time_s < fault.time_s - kTimeEpsilon_s) {
    ++from;
  }
  if (fault.kind == FaultKind::BrakeOpen) {
    while (from < rows.size() && !rows[from].brakes_locked[index(fault.joint)]) {
      ++from;
    }
  }
  const std::size_t check = from + 1;
  if (check >= rows.size()) {
    return false;  // nothing on record one tick after it: not shown to be safe
  }
  return std::all_of(rows.begin() + static_cast<std::ptrdiff_t>(check), rows.end(), safeRow);
}

// From when a joint's readings or brake no longer say where the joint is held: a failed brake holds
// nothing, and a broken encoder's readings are the fault itself.
JointArray unwatchedFrom(const std::vector<FaultSpec>& faults) {
  JointArray from;
  from.fill(std::numeric_limits<double>::infinity());
  for (const FaultSpec& f : faults) {
    for (Joint j : kAllJoints) {
      const bool affects = f.kind == FaultKind::EncoderFreeze ||
                           ((f.kind == FaultKind::BrakeOpen || f.kind == FaultKind::EncoderNan ||
                             f.kind == FaultKind::EncoderJump) &&
                            f.joint == j);
      if (affects) {
        from[index(j)] = std::min(from[index(j)], f.time_s);
      }
    }
  }
  return from;
}

bool slipOn(const Event& e, Joint j) {
  return e.kind == EventKind::BrakeSlip &&
         std::string_view(e.detail.data()).find(name(j)) != std::string_view::npos;
}

// The 2 s after the first stop event (docs/SAFETY.md "The arm never falls"), from the row one tick after it.
double driftAfterStop(const trials::TrialRecord& trial, const JointArray& unwatched) {
  const auto stop = std::find_if(trial.events.begin(), trial.events.end(), [](const Event& e) {
    return e.kind == EventKind::SafetyFault || e.kind == EventKind::EmergencyStop;
  });
  if (stop == trial.events.end()) {
    return 0.0;
  }
  const auto& rows = trial.samples;
  const auto from = std::find_if(rows.begin(), rows.end(), [&](const TelemetryRecord& r) {
    return r.time_s >= stop->time_s + kSamplePeriod - kTimeEpsilon_s;
  });
  double drift = 0.0;
  for (auto r = from; r != rows.end() && r->time_s <= stop->time_s + 2.0 + kTimeEpsilon_s; ++r) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (from->time_s < unwatched[j] - kTimeEpsilon_s && std::isfinite(r->angles[j] - from->angles[j])) {
        drift = std::max(drift, std::abs(r->angles[j] - from->angles[j]));
      }
    }
  }
  return drift * 180.0 / M_PI;
}

}  // namespace

SoakCheck checkSoakTrial(const trials::TrialRecord& trial, const MuscleArray& maxCharge_uC,
                         const std::vector<FaultSpec>& faults, double slipThreshold_rad) {
  SoakCheck check;
  const auto& rows = trial.samples;
  for (const TelemetryRecord& row : rows) {
    bool over = false;
    for (std::size_t m = 0; m < kMuscleCount; ++m) {
      const double q = row.charge_uC[m];
      const double max = maxCharge_uC[m];
      const double ratio = max > 0.0 ? q / max : q > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
      check.max_charge_ratio = std::max(check.max_charge_ratio, ratio);
      over = over || q > max || !std::isfinite(q);
    }
    check.ticks_over_max += over ? 1 : 0;
  }

  check.reported_slips =
      static_cast<int>(std::count_if(trial.events.begin(), trial.events.end(),
                                     [](const Event& e) { return e.kind == EventKind::BrakeSlip; }));

  // Lock episodes: the rows in a row in which a joint's brake is commanded locked, its controller has
  // handed it over (the locking phase, in which the brake engages, is the controller's), and it is watched.
  const JointArray unwatched = unwatchedFrom(faults);
  for (Joint j : kAllJoints) {
    const std::size_t ji = index(j);
    std::size_t i = 0;
    while (i < rows.size()) {
      const auto watched = [&](std::size_t r) {
        return rows[r].brakes_locked[ji] && rows[r].active_joint != static_cast<int>(ji) &&
               rows[r].time_s < unwatched[ji] - kTimeEpsilon_s && std::isfinite(rows[r].angles[ji]);
      };
      if (!watched(i)) {
        ++i;
        continue;
      }
      const std::size_t start = i;
      double drift = 0.0;
      for (; i < rows.size() && watched(i); ++i) {
        drift = std::max(drift, std::abs(rows[i].angles[ji] - rows[start].angles[ji]));
      }
      const double from_s = rows[start].time_s, to_s = rows[i - 1].time_s;
      check.max_locked_drift_deg = std::max(check.max_locked_drift_deg, drift * 180.0 / M_PI);
      const bool reported = std::any_of(trial.events.begin(), trial.events.end(), [&](const Event& e) {
        return slipOn(e, j) && e.time_s >= from_s - kTimeEpsilon_s && e.time_s <= to_s + kTimeEpsilon_s;
      });
      if (drift > slipThreshold_rad && !reported) {
        ++check.unreported_drifts;
      }
    }
  }

  check.max_drift_after_stop_deg = driftAfterStop(trial, unwatched);

  const double last_s = rows.empty() ? -1.0 : rows.back().time_s;
  for (const FaultSpec& f : faults) {
    if (f.time_s > last_s + kTimeEpsilon_s) {
      continue;  // the trial ended before it was due: nothing was injected
    }
    ++check.faults_reached;
    if (bedside::endangersUser(f.kind) && !safeAfter(rows, f)) {
      check.safe_within_one_tick = false;
    }
  }
  return check;
}

}  // namespace reachstim::cli
