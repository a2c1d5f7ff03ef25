#include "engine/trials/trial_success.h"

namespace reachstim::trials {

TrialSuccess judgeTaskSuccess(const TrialRecord& trial) {
  TrialSuccess result;
  for (std::size_t i = 0; i < trial.movements.size(); ++i) {
    const MovementResult& m = trial.movements[i];
    const double distance = (m.tracker_g - m.target_g).norm();
    if (m.tracker_valid && distance <= kTaskSuccessRadius_m) {
      continue;
    }
    if (result.failing_movements++ == 0) {
      result.movement = static_cast<int>(i);
      result.failure = m.tracker_valid ? SuccessFailure::TooFar : SuccessFailure::TrackerInvalid;
      result.distance_m = m.tracker_valid ? distance : 0.0;
    }
  }
  if (trial.outcome != TrialOutcome::Completed) {
    result.failure = SuccessFailure::NotCompleted;  // the outcome is the first reason a reader wants
  } else if (trial.movements.empty()) {
    result.failure = SuccessFailure::NoMovements;
  } else if (result.failing_movements == 0) {
    result.failure = SuccessFailure::None;
  }
  result.success = result.failure == SuccessFailure::None;
  return result;
}

int countTaskSuccesses(const std::vector<TrialRecord>& trials) {
  int succeeded = 0;
  for (const auto& t : trials) {
    succeeded += judgeTaskSuccess(t).success ? 1 : 0;
  }
  return succeeded;
}

double taskSuccessFraction(const std::vector<TrialRecord>& trials) {
  return trials.empty()
             ? 0.0
             : static_cast<double>(countTaskSuccesses(trials)) / static_cast<double>(trials.size());
}

}  // namespace reachstim::trials
