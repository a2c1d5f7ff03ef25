#pragma once
// How a joint arrives at its brake (issue 14): per movement and per moved joint, the joint speed at the
// tick its brake locks and how far it slides after that, from the 25 Hz samples of the trial.
// - The lock tick is the first sample inside the movement (start_s <= time_s <= end_s) whose brake is
//   locked right after a sample where it was released. A joint whose brake was never released inside the
//   movement was not moved; one released but not locked again by end_s has no lock (both: no figures).
// - Speed at lock: |angle(lock) - angle(previous sample)| / their time apart, deg/s: the speed the joint
//   had over the last sample period before the brake closed (a backward difference; the samples hold
//   angles, not velocities).
// - Slide after lock: the largest |angle - angle(lock)| over the samples from the lock tick until the
//   movement's end_s or the sample before the brake's next release, whichever is first, deg. Absolute,
//   because a slide either way moves the hand off its target; the largest rather than the last value,
//   because a joint that overshoots and springs back still left its target.
// Any thread; not real-time safe (allocates).

#include "engine/trials/trial_record.h"

#include <array>
#include <vector>

namespace reachstim::trials {

struct JointLock {
  bool locked = false;  // false: not moved, or not locked again within the movement (no figures)
  double time_s = 0.0;  // the lock tick
  double speed_deg_s = 0.0;
  double slide_deg = 0.0;
};

using MovementLocks = std::array<JointLock, kJointCount>;

MovementLocks movementLocks(const TrialRecord& trial, const MovementResult& movement);

// Linear interpolation between the order statistics (q = 0.5 the median, 0.95 the p95; numpy's default);
// NaN for no values.
double quantile(std::vector<double> values, double q);

struct LockSummary {
  int count = 0;  // locks that entered
  double speed_median_deg_s = 0.0;
  double speed_p95_deg_s = 0.0;
  double slide_median_deg = 0.0;
  double slide_p95_deg = 0.0;
};

// Collects the locks of every movement of the trials it is given, per joint, and summarises them (so a
// study pools its subjects without copying their records).
class LockCollector {
 public:
  void add(const TrialRecord& trial);
  std::array<LockSummary, kJointCount> summary() const;

 private:
  std::array<std::vector<double>, kJointCount> speeds_deg_s_;
  std::array<std::vector<double>, kJointCount> slides_deg_;
};

// Over every movement of the trials, per joint.
std::array<LockSummary, kJointCount> summarizeLocks(const std::vector<TrialRecord>& trials);

}  // namespace reachstim::trials
