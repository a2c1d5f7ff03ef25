#pragma once
// How a task's state reads as the end of a trial: whether it has ended, and the outcome a trial record
// keeps (the headless trial, the GUI's trial activity and its controller all decide it here). Any thread.

#include "engine/tasks/task_state_machine.h"
#include "engine/trials/trial_record.h"

namespace reachstim::bedside {

inline bool taskEnded(tasks::TaskState state) {
  using S = tasks::TaskState;
  return state == S::Completed || state == S::Stopped || state == S::Aborted || state == S::EmergencyStopped;
}

// Stopped (the user said STOP) and Aborted both end the trial as aborted.
inline trials::TrialOutcome outcomeOf(tasks::TaskState state) {
  switch (state) {
    case tasks::TaskState::Completed:
      return trials::TrialOutcome::Completed;
    case tasks::TaskState::EmergencyStopped:
      return trials::TrialOutcome::EmergencyStop;
    default:
      return trials::TrialOutcome::Aborted;
  }
}

}  // namespace reachstim::bedside
