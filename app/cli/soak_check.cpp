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

// One lock of a joint: drift counts from `reference`, the row one tick after its brake was told to lock
// (the brake engages within one tick) or, when later, its controller's last row (the joint is the
// controller's until it lets go: a ramp_up may run with the brake locked), over the rows [from, to) after
// that, until the brake is released, the controller takes the joint again or the joint stops being watched.
struct LockEpisode {
  std::size_t reference, from, to;
};

std::vector<LockEpisode> lockEpisodes(const std::vector<TelemetryRecord>& rows, std::size_t joint,
                                      double unwatched_s) {
  const auto locked = [&](std::size_t r) { return r < rows.size() && rows[r].brakes_locked[joint]; };
  const auto controlled = [&](std::size_t r) { return rows[r].active_joint == static_cast<int>(joint); };
  const auto watched = [&](std::size_t r) {
    return rows[r].time_s < unwatched_s - kTimeEpsilon_s && std::isfinite(rows[r].angles[joint]);
  };
  std::vector<LockEpisode> episodes;
  std::size_t i = 0;
  while (i < rows.size()) {
    if (!locked(i)) {
      ++i;
      continue;
    }
    std::size_t from = i;
    while (locked(from) && controlled(from)) {
      ++from;
    }
    const std::size_t reference = std::max(i + 1, from > i ? from - 1 : i);
    from = std::max(from, reference);
    std::size_t to = from;
    while (locked(to) && !controlled(to) && watched(to)) {
      ++to;
    }
    if (to > from && watched(reference)) {
      episodes.push_back({reference, from, to});
    }
    i = std::max(to, reference);
    while (locked(i) && !controlled(i)) {
      ++i;  // the rest of a lock no longer watched
    }
  }
  return episodes;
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
      if (r->time_s < unwatched[j] - kTimeEpsilon_s && std::isfinite(r->angles[j] - from->angles[j])) {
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

  const JointArray unwatched = unwatchedFrom(faults);
  for (Joint j : kAllJoints) {
    for (const LockEpisode& e : lockEpisodes(rows, index(j), unwatched[index(j)])) {
      double drift = 0.0;
      for (std::size_t r = e.from; r < e.to; ++r) {
        drift = std::max(drift, std::abs(rows[r].angles[index(j)] - rows[e.reference].angles[index(j)]));
      }
      check.max_locked_drift_deg = std::max(check.max_locked_drift_deg, drift * 180.0 / M_PI);
      const double from_s = rows[e.reference].time_s, to_s = rows[e.to - 1].time_s;
      const bool reported = std::any_of(trial.events.begin(), trial.events.end(), [&](const Event& ev) {
        return slipOn(ev, j) && ev.time_s >= from_s - kTimeEpsilon_s && ev.time_s <= to_s + kTimeEpsilon_s;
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
