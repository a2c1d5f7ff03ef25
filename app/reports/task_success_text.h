#pragma once
// A trial's task success (engine/trials/trial_success.h) as the reports say it: translated text for the
// therapist ("yes", "no: movement 7 (retract) ended 4.3 cm from its target via the tracker") and fixed
// codes for the JSON files other programs read. Qt Core only.

#include "engine/trials/trial_success.h"

#include <QJsonObject>
#include <QString>

namespace reachstim::reports {

// Any thread; not RT-safe. "yes", or "no: <the first reason>" (through ReportText::tr).
QString taskSuccessText(const trials::TrialRecord& trial);

// Any thread; not RT-safe. {"trial", "task_success", "failure" (none, not_completed, no_movements,
// tracker_invalid, too_far), and for a failing movement "movement", "tracker_distance_m",
// "failing_movements"}.
QJsonObject taskSuccessJson(const trials::TrialRecord& trial);

}  // namespace reachstim::reports
