#include "app/reports/trial_summary.h"

#include "app/reports/task_success_text.h"
#include "engine/trials/lock_metrics.h"

#include <QJsonArray>

#include <cmath>

namespace reachstim::reports {

namespace {

QJsonArray vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

QJsonObject errorJson(const trials::ErrorSummary& e) {
  return QJsonObject{{"count", e.count},
                     {"mean_error_m", vec(e.mean)},
                     {"sd_m", vec(e.sd)},
                     {"norm_of_mean_m", e.mean_norm_m},
                     {"mean_distance_m", e.mean_distance_m}};
}

QJsonObject figuresJson(const PositionFigures& f) {
  return QJsonObject{
      {"all", errorJson(f.all)}, {"mouth", errorJson(f.mouth)}, {"object", errorJson(f.object)}};
}

QJsonValue finiteOrNull(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonObject locksJson(const std::vector<trials::TrialRecord>& trials) {
  QJsonObject locks;
  const auto summary = trials::summarizeLocks(trials);
  for (Joint j : kAllJoints) {
    const trials::LockSummary& l = summary[index(j)];
    locks[QString::fromUtf8(name(j).data())] =
        QJsonObject{{"count", l.count},
                    {"speed_at_lock_median_deg_s", finiteOrNull(l.speed_median_deg_s)},
                    {"speed_at_lock_p95_deg_s", finiteOrNull(l.speed_p95_deg_s)},
                    {"slide_after_lock_median_deg", finiteOrNull(l.slide_median_deg)},
                    {"slide_after_lock_p95_deg", finiteOrNull(l.slide_p95_deg)}};
  }
  return locks;
}

}  // namespace

PositionFigures positionFigures(const std::vector<trials::TrialRecord>& trials, trials::ErrorSource source) {
  return PositionFigures{trials::summarizeErrors(trials, source),
                         trials::summarizeErrors(trials, source, {kMouthMovement}),
                         trials::summarizeErrors(trials, source, {kObjectMovement})};
}

QJsonObject summaryJson(const std::vector<trials::TrialRecord>& trials) {
  QJsonObject summary;
  int completed = 0;
  int slips = 0;
  int corrections = 0;
  for (const auto& t : trials) {
    completed += t.outcome == trials::TrialOutcome::Completed ? 1 : 0;
    for (const auto& m : t.movements) {
      slips += m.slips;
      corrections += m.corrections;
    }
  }
  if (!trials.empty()) {
    summary["subject"] = QString::fromStdString(trials.front().subject);
    summary["task"] = QString::fromStdString(trials.front().task);
  }
  summary["trials"] = static_cast<int>(trials.size());
  summary["completed"] = completed;
  QJsonArray outcomes;
  for (const auto& t : trials) {
    outcomes.append(trials::name(t.outcome));
  }
  summary["outcomes"] = outcomes;
  summary["via_exo"] = figuresJson(positionFigures(trials, trials::ErrorSource::Exoskeleton));
  summary["via_tracker"] = figuresJson(positionFigures(trials, trials::ErrorSource::Tracker));

  const trials::DurationSummary d = trials::summarizeDurations(trials);
  QJsonArray movements;
  for (std::size_t i = 0; i < d.movements.size(); ++i) {
    movements.append(QJsonObject{
        {"movement", QString::fromStdString(d.movements[i])}, {"mean_s", d.mean_s[i]}, {"sd_s", d.sd_s[i]}});
  }
  summary["durations"] =
      QJsonObject{{"movements", movements}, {"total_mean_s", d.total_mean_s}, {"total_sd_s", d.total_sd_s}};
  summary["slips"] = slips;
  summary["slip_corrections"] = corrections;
  // Task success (engine/trials/trial_success.h): `task_success` is true when every trial of the run
  // succeeded (for a one-trial run: that trial's success); the fraction and each trial's verdict beside it.
  QJsonArray verdicts;
  bool allSucceeded = !trials.empty();
  for (const auto& t : trials) {
    const QJsonObject verdict = taskSuccessJson(t);
    allSucceeded = allSucceeded && verdict["task_success"].toBool();
    verdicts.append(verdict);
  }
  summary["task_success"] = allSucceeded;
  summary["task_success_fraction"] = trials::taskSuccessFraction(trials);
  summary["task_success_trials"] = verdicts;
  summary["locks"] = locksJson(trials);
  return summary;
}

}  // namespace reachstim::reports
