#pragma once
// The arm-drop probe (docs/SAFETY.md "The arm never falls"): on the virtual patient, the whole headless
// set-up and one task trial, stopped at a chosen moment, then 2 s of what the arm does with zero charge and
// every brake locked. How far each joint moves in those 2 s is the figure.
//
// The stop goes through the real safety path: at the stop moment the elbow encoder starts reading NaN, so
// the SafetySupervisor latches in the very next tick and writes zero charge and locked brakes in it, the same
// tick-exact stop an emergency stop gets (ARCHITECTURE.md "Safety is part of the tick"). The set-up or the
// trial then ends as it does after any fault; the probe keeps the world running with the safe command until
// 2 s have passed. Deterministic: a subject's runs are identical up to the stop, so a reference run without a
// stop gives the phase every stop moment belongs to.
//
// Calling thread only; allocates; not real-time.

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/tasks/task_definition.h"

#include <string>
#include <vector>

namespace reachstim::armdrop {

inline constexpr double kWatch_s = 2.0;  // the "in the 2 s after it"

// One phase of the run on the patient's clock (the set-up starts at 0, the trial follows it).
struct PhaseSpan {
  std::string name;  // "thresholds deltoid_med", "poses", ..., "trial 4 mouth", "trial (between movements)"
  double start_s = 0.0;
  double end_s = 0.0;
};

// The phases of `subject`'s run without a stop. An error if the subject is unknown or the run fails.
Result<std::vector<PhaseSpan>> referencePhases(const std::string& subject, const tasks::TaskDefinition& task);

// One tick of the elbow around a stop, for finding out why a joint slid (bench_arm_drop --trace).
struct TraceRow {
  double t_s = 0.0;
  JointArray angle_rad{};  // true angles
  JointArray velocity_rad_s{};
  double biceps_uC = 0.0;             // the charge the stimulator applies now
  double biceps_torque_Nm = 0.0;      // what the muscle pulls with now (it lags the charge)
  double elbow_brake_Nm = 0.0;        // the elbow brake's friction torque in the last physics step
  double elbow_brake_fraction = 0.0;  // 0 released .. 1 engaged
  bool elbow_stuck = false;           // the brake holds the forearm still (static friction)
};

struct StopOutcome {
  bool stopped = false;         // false: the run ended before the stop moment
  double stop_s = 0.0;          // the tick that wrote the safe command
  JointArray moved_rad{};       // per joint, the largest |angle - angle at the stop| within kWatch_s (truth)
  JointArray angle_at_stop{};   // true angles at the stop
  std::string ended;            // how the run ended ("set-up: safety stop ...", "trial: emergency_stop", ...)
  std::vector<TraceRow> trace;  // every tick from trace_before_s before the stop to kWatch_s after it
};

// Runs `subject`'s set-up and trial with a stop at `stop_s` (patient clock); with trace_before_s > 0 the
// outcome's trace holds the ticks from that long before the stop to kWatch_s after it.
Result<StopOutcome> stopAt(const std::string& subject, const tasks::TaskDefinition& task, double stop_s,
                           double trace_before_s = 0.0);

// The phase `t_s` falls in ("" if none).
std::string phaseAt(const std::vector<PhaseSpan>& phases, double t_s);

}  // namespace reachstim::armdrop
