#pragma once
// The rows the storage layer reads and writes, as plain values. Identifiers are the database's
// integer keys; 0 means "none" (e.g. a trial recorded without a session).

#include "engine/common/result.h"
#include "engine/trials/trial_record.h"

#include <QDate>
#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <vector>

namespace reachstim::storage {

// Result<Done>: success without a value.
struct Done {};
using Status = Result<Done>;

struct Patient {
  std::int64_t id = 0;
  QString code;   // pseudonymised code, e.g. "P-0042"; a name is never required
  QString notes;  // optional free text
  QDateTime created_at;
};

struct SessionInfo {
  std::int64_t id = 0;
  std::int64_t patient_id = 0;
  QDate date;
  QString therapist;
  QString exoskeleton_notes;  // fit, spring setting, strap positions
  QString electrode_notes;    // electrode sizes and placement
};

// One set-up result (thresholds, kinematic calibration, shoulder design, ...) as versioned JSON, so that
// a later session can start from the last good one.
struct Calibration {
  std::int64_t id = 0;
  std::int64_t session_id = 0;
  QString kind;            // e.g. "setup"
  int format_version = 1;  // version of the JSON layout of `result`
  bool good = false;       // the therapist accepted it
  QJsonObject result;
  QDateTime created_at;
};

struct TrialStart {
  std::int64_t session_id = 0;  // 0: not part of a stored session (headless runs)
  QString subject;              // subject / patient code as it appears in the report files
  int trial_number = 1;
  QString task;
  QDateTime started_at = QDateTime::currentDateTimeUtc();
};

struct TrialEnd {
  trials::TrialOutcome outcome = trials::TrialOutcome::Completed;
  std::vector<trials::MovementResult> movements;
  std::uint64_t samples_dropped = 0;  // pushes refused by a full telemetry queue during the trial
  std::uint64_t events_dropped = 0;
  QDateTime ended_at = QDateTime::currentDateTimeUtc();
};

struct TrialInfo {
  std::int64_t id = 0;
  std::int64_t session_id = 0;
  QString subject;
  int trial_number = 0;
  QString task;
  QDateTime started_at;
  QDateTime ended_at;  // invalid while running and for interrupted trials
  bool running = false;
  trials::TrialOutcome outcome = trials::TrialOutcome::Interrupted;
  double end_s = 0.0;  // trial time of the last stored sample
  std::int64_t samples = 0;
  std::int64_t events = 0;
  std::int64_t movements = 0;
  std::uint64_t samples_dropped = 0;
  std::uint64_t events_dropped = 0;
};

}  // namespace reachstim::storage
