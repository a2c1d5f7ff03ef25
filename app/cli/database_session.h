#pragma once
// `reachstim-cli trial --db FILE --patient CODE`: the run becomes one stored session of that patient, as a
// session in the application is: the patient is found by code (or added), a session of `date` is added,
// and the set-up result is stored as its calibration, so `report --session last` and `progress` read
// headless runs too.

#include "app/bedside/setup_result.h"
#include "engine/common/result.h"

#include <QDate>
#include <QString>

#include <cstdint>

namespace reachstim::cli {

struct CliSession {
  QString patient_code;
  QDate date;       // invalid: today
  QString subject;  // the virtual patient, noted in the session's exoskeleton notes
};

// Main thread; file I/O. How many sessions of the patient `code` the database holds before `date` (0 for
// a patient it does not know yet): the training the virtual patient has had (sim::sessionSubject).
Result<int> earlierSessionCount(const QString& databasePath, const QString& code, const QDate& date);

// Main thread; file I/O. Returns the new session's id; an error names the file and what failed.
Result<std::int64_t> storeCliSession(const QString& databasePath, const CliSession& session,
                                     const bedside::SetupResult& setup);

}  // namespace reachstim::cli
