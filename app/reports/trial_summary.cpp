#include "app/reports/trial_summary.h"

#include <QJsonArray>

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
  return summary;
}

}  // namespace reachstim::reports
