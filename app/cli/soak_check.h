#pragma once
// The soak's property (docs/SAFETY.md "Randomised soak"), checked on one trial from what the trial itself
// recorded: its timeseries rows, its events, and the calibration's per-muscle maximum charge. Pure: the
// same record always gives the same columns, so a test can feed it a record that breaks the property.

#include "devices/interfaces/fault_drill.h"
#include "engine/common/arm.h"
#include "engine/trials/trial_record.h"

#include <vector>

namespace reachstim::cli {

struct SoakCheck {
  double max_charge_ratio = 0.0;      // largest charge / that muscle's calibrated maximum, over every row
  int ticks_over_max = 0;             // rows in which any charge exceeds its maximum
  double max_locked_drift_deg = 0.0;  // largest move of a watched locked joint from where it was locked
  int reported_slips = 0;             // brake_slip events
  // The largest move of a watched joint in the 2 s after the trial's safe stop, from where it was one tick
  // after the stop (its brake engaged): what "the arm never falls" bounds. Reported, not in holds().
  double max_drift_after_stop_deg = 0.0;
  int unreported_drifts =
      0;  // lock episodes that drifted past the slip threshold without a slip on that joint
  bool safe_within_one_tick = true;  // every endangering fault reached: safe from the row one tick after it
  int faults_reached = 0;            // faults whose time lies within the recorded rows

  bool holds() const { return ticks_over_max == 0 && unreported_drifts == 0 && safe_within_one_tick; }
};

// Any thread; allocates. `maxCharge_uC` per muscle (index(Muscle)); `faults` as the trial was given them;
// `slipThreshold_rad` the drift a locked joint may show without a reported slip (MotionConfig).
SoakCheck checkSoakTrial(const trials::TrialRecord& trial, const MuscleArray& maxCharge_uC,
                         const std::vector<FaultSpec>& faults, double slipThreshold_rad);

}  // namespace reachstim::cli
