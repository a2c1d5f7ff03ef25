#pragma once
// summary.json of a headless trial run and the per-subject rows of the study tables: the figures of the
// paper's Tables 2-4 computed from the same movement rows that movements.csv holds.

#include "engine/trials/trial_record.h"
#include "engine/trials/trial_statistics.h"

#include <QJsonObject>

#include <vector>

namespace reachstim::reports {

// The movements Table 3 reports separately (names from the task definition; contracts).
inline constexpr const char* kObjectMovement = "object";
inline constexpr const char* kMouthMovement = "mouth";

struct PositionFigures {
  trials::ErrorSummary all;
  trials::ErrorSummary mouth;
  trials::ErrorSummary object;
};

PositionFigures positionFigures(const std::vector<trials::TrialRecord>& trials, trials::ErrorSource source);

// Everything of one subject's trials: errors (m), durations (s), counts.
QJsonObject summaryJson(const std::vector<trials::TrialRecord>& trials);

}  // namespace reachstim::reports
