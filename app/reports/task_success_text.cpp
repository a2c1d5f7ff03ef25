#include "app/reports/task_success_text.h"

#include "app/reports/report_text.h"

namespace reachstim::reports {

namespace {

const char* failureCode(trials::SuccessFailure failure) {
  switch (failure) {
    case trials::SuccessFailure::None:
      return "none";
    case trials::SuccessFailure::NotCompleted:
      return "not_completed";
    case trials::SuccessFailure::NoMovements:
      return "no_movements";
    case trials::SuccessFailure::TrackerInvalid:
      return "tracker_invalid";
    case trials::SuccessFailure::TooFar:
      return "too_far";
  }
  return "unknown";
}

QString movementName(const trials::TrialRecord& trial, int movement) {
  return movement >= 0 && movement < static_cast<int>(trial.movements.size())
             ? QString::fromStdString(trial.movements[static_cast<std::size_t>(movement)].name)
             : QString();
}

}  // namespace

QString taskSuccessText(const trials::TrialRecord& trial) {
  const trials::TrialSuccess s = trials::judgeTaskSuccess(trial);
  const QString movement = movementName(trial, s.movement);
  switch (s.failure) {
    case trials::SuccessFailure::None:
      return ReportText::tr("yes");
    case trials::SuccessFailure::NotCompleted:
      return ReportText::tr("no: the trial did not complete (%1)").arg(trials::name(trial.outcome));
    case trials::SuccessFailure::NoMovements:
      return ReportText::tr("no: no movement finished");
    case trials::SuccessFailure::TrackerInvalid:
      return ReportText::tr("no: movement %1 (%2) ended without a valid tracker reading")
          .arg(s.movement + 1)
          .arg(movement);
    case trials::SuccessFailure::TooFar:
      return ReportText::tr(
                 "no: movement %1 (%2) ended %3 cm from its target via the tracker "
                 "(%4 of %5 movements beyond 3 cm)")
          .arg(s.movement + 1)
          .arg(movement)
          .arg(QString::number(100.0 * s.distance_m, 'f', 1))
          .arg(s.failing_movements)
          .arg(trial.movements.size());
  }
  return ReportText::tr("no");
}

QJsonObject taskSuccessJson(const trials::TrialRecord& trial) {
  const trials::TrialSuccess s = trials::judgeTaskSuccess(trial);
  QJsonObject o{{"trial", trial.trial}, {"task_success", s.success}, {"failure", failureCode(s.failure)}};
  if (s.movement >= 0) {
    o["movement"] = movementName(trial, s.movement);
    o["failing_movements"] = s.failing_movements;
    if (s.failure == trials::SuccessFailure::TooFar) {
      o["tracker_distance_m"] = s.distance_m;
    }
  }
  return o;
}

}  // namespace reachstim::reports
