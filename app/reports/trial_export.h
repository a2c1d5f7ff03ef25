#pragma once
// A recorded trial written out as the files `reachstim-cli trial --out` writes (movements.csv,
// timeseries.csv, events.csv through app/reports, same headers and values) plus trial.json with its
// ids and outcome. Used by `reachstim-cli export` and the GUI.

#include "app/storage/trial_store.h"

#include <QJsonObject>

namespace reachstim::reports {

// Any thread; not RT-safe. trial.json's content for the trial.
QJsonObject trialJson(const storage::TrialInfo& info);

// Owning thread of the store; not RT-safe. Writes the four files into `dir` (created if needed) and
// returns trial.json's content with "files" added.
Result<QJsonObject> exportTrial(storage::TrialStore& store, std::int64_t trialId, const QString& dir);

}  // namespace reachstim::reports
