#pragma once
// A whole session out of the store: patient, session notes, calibrations and every trial, for the
// session files (all trials' movements in one movements.csv, as the study tables read them) and the PDF
// session report.

#include "app/storage/trial_store.h"

#include <QJsonObject>

namespace reachstim::reports {

struct SessionReport {
  storage::Patient patient;
  storage::SessionInfo session;
  std::vector<storage::Calibration> calibrations;  // oldest first
  std::vector<storage::TrialInfo> trials;          // in id order, with counts
  std::vector<trials::TrialRecord> records;       // the same trials, same order
};

// Owning thread of the store; not RT-safe. Loads everything (samples too).
Result<SessionReport> loadSessionReport(storage::TrialStore& store, std::int64_t sessionId);

// Any thread; not RT-safe. session.json's content: ids, patient code, notes, calibrations (without their
// JSON bodies), and each trial as in trial.json.
QJsonObject sessionJson(const SessionReport& report);

// Owning thread of the store; not RT-safe. Writes movements.csv, timeseries.csv and events.csv with all
// the session's trials (app/reports, the contract headers) and session.json into `dir`; returns
// session.json's content with "files" added.
Result<QJsonObject> exportSession(storage::TrialStore& store, std::int64_t sessionId, const QString& dir);

}  // namespace reachstim::reports
