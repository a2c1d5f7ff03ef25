#pragma once
// Whether a trial did its task (issue 14's task success): it completed, and every movement ended within
// 3 cm of its target as the tracker saw it. The tracker is the independent check of where the hand is; the
// exoskeleton's kinematics is what is being checked, so a movement without a valid tracker reading counts
// as not within 3 cm, never as judged by the exoskeleton instead (which would let the system grade its own
// positioning). The paper's subjects were scored by other means (MUNDUS: observers scored sub-actions 0-2;
// Cleveland's FES arm: 11 of 12 drinking attempts); this is our measurable stand-in.
// Any thread; not real-time safe (plain computation over a finished record).

#include "engine/trials/trial_record.h"

#include <vector>

namespace reachstim::trials {

inline constexpr double kTaskSuccessRadius_m = 0.03;  // "within 3 cm" (inclusive)

enum class SuccessFailure {
  None,            // the trial succeeded
  NotCompleted,    // aborted, emergency stop or interrupted
  NoMovements,     // completed without a single movement: nothing was shown to be reached
  TrackerInvalid,  // a movement ended without a valid tracker reading
  TooFar,          // a movement ended more than 3 cm from its target via the tracker
};

struct TrialSuccess {
  bool success = false;
  SuccessFailure failure = SuccessFailure::NotCompleted;  // the first reason found (outcome, then movements)
  int movement = -1;                                      // index of the first failing movement, -1 = none
  double distance_m = 0.0;                                // its tracker distance (TooFar only)
  int failing_movements = 0;                              // movements not within 3 cm (or without tracker)
};

TrialSuccess judgeTaskSuccess(const TrialRecord& trial);

// Trials that succeeded, and that count / trials (0 for no trials).
int countTaskSuccesses(const std::vector<TrialRecord>& trials);
double taskSuccessFraction(const std::vector<TrialRecord>& trials);

}  // namespace reachstim::trials
