#pragma once
// summary.json of a headless trial run and the per-subject rows of the study tables: the figures of the
// paper's Tables 2-4 computed from the same movement rows that movements.csv holds.

#include "engine/session/trial_record.h"
#include "engine/session/trial_statistics.h"

#include <QJsonObject>

#include <vector>

namespace reachstim::reports {

// The movements Table 3 reports separately (names from the task definition; contracts).
inline constexpr const char* kObjectMovement = "object";
inline constexpr const char* kMouthMovement = "mouth";

struct PositionFigures {
  session::ErrorSummary all;
  session::ErrorSummary mouth;
  session::ErrorSummary object;
};

PositionFigures positionFigures(const std::vector<session::TrialRecord>& trials, session::ErrorSource source);

// Everything of one subject's trials: errors (m), durations (s), counts.
QJsonObject summaryJson(const std::vector<session::TrialRecord>& trials);

}  // namespace reachstim::reports
