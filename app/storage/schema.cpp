#include "app/storage/schema.h"

#include "app/storage/sql_helpers.h"

#include <QDateTime>
#include <QSqlQuery>

#include <array>

namespace reachstim::storage {

namespace {

struct Migration {
  int version;
  const char* description;
  std::initializer_list<const char*> statements;
};

// Version 1: everything a trial needs. Angles in rad, positions in m, charge in uC, times in s (trial
// time) or ISO 8601 UTC text (wall clock). A NULL reference means "joint not controlled".
const Migration kMigration1{
    1,
    "patients, sessions, calibrations, trials, samples, events, movements",
    {
        "CREATE TABLE patients ("
        " id INTEGER PRIMARY KEY,"
        " code TEXT NOT NULL UNIQUE,"
        " notes TEXT NOT NULL DEFAULT '',"
        " created_at TEXT NOT NULL)",

        "CREATE TABLE sessions ("
        " id INTEGER PRIMARY KEY,"
        " patient_id INTEGER NOT NULL REFERENCES patients(id),"
        " date TEXT NOT NULL,"
        " therapist TEXT NOT NULL DEFAULT '',"
        " exoskeleton_notes TEXT NOT NULL DEFAULT '',"
        " electrode_notes TEXT NOT NULL DEFAULT '')",

        "CREATE TABLE calibrations ("
        " id INTEGER PRIMARY KEY,"
        " session_id INTEGER NOT NULL REFERENCES sessions(id),"
        " kind TEXT NOT NULL,"
        " format_version INTEGER NOT NULL,"
        " good INTEGER NOT NULL,"
        " result_json TEXT NOT NULL,"
        " created_at TEXT NOT NULL)",

        "CREATE TABLE trials ("
        " id INTEGER PRIMARY KEY,"
        " session_id INTEGER REFERENCES sessions(id),"
        " subject TEXT NOT NULL,"
        " trial_number INTEGER NOT NULL,"
        " task TEXT NOT NULL,"
        " started_at TEXT NOT NULL,"
        " ended_at TEXT,"
        " running INTEGER NOT NULL DEFAULT 1,"
        " outcome TEXT NOT NULL DEFAULT 'interrupted'"
        "  CHECK (outcome IN ('completed', 'aborted', 'emergency_stop', 'interrupted')),"
        " end_s REAL)",

        "CREATE TABLE samples ("
        " trial_id INTEGER NOT NULL REFERENCES trials(id),"
        " seq INTEGER NOT NULL,"
        " time_s REAL NOT NULL,"
        " theta_u REAL, phi_u REAL, theta_f REAL,"
        " ref_theta_u REAL, ref_phi_u REAL, ref_theta_f REAL,"
        " q_biceps REAL, q_deltoid_ant REAL, q_deltoid_post REAL, q_deltoid_med REAL,"
        " brake_theta_u INTEGER, brake_phi_u INTEGER, brake_theta_f INTEGER,"
        " tracker_x_k REAL, tracker_y_k REAL, tracker_z_k REAL, tracker_valid INTEGER,"
        " movement INTEGER, active_joint INTEGER, phase INTEGER,"
        " PRIMARY KEY (trial_id, seq)) WITHOUT ROWID",

        "CREATE TABLE events ("
        " trial_id INTEGER NOT NULL REFERENCES trials(id),"
        " seq INTEGER NOT NULL,"
        " time_s REAL NOT NULL,"
        " kind TEXT NOT NULL,"
        " detail TEXT NOT NULL,"
        " PRIMARY KEY (trial_id, seq)) WITHOUT ROWID",

        "CREATE TABLE movements ("
        " trial_id INTEGER NOT NULL REFERENCES trials(id),"
        " ordinal INTEGER NOT NULL,"
        " name TEXT NOT NULL,"
        " start_s REAL, end_s REAL, active_s REAL,"
        " target_x REAL, target_y REAL, target_z REAL,"
        " exo_x REAL, exo_y REAL, exo_z REAL,"
        " tracker_x REAL, tracker_y REAL, tracker_z REAL, tracker_valid INTEGER,"
        " slips INTEGER, corrections INTEGER, outcome TEXT NOT NULL,"
        " PRIMARY KEY (trial_id, ordinal)) WITHOUT ROWID",
    }};

// Version 2: how many records a full queue refused during the trial, so a report can say it is
// incomplete; and the lookups the session views make.
const Migration kMigration2{2,
                            "trial loss counters; session indexes",
                            {
                                "ALTER TABLE trials ADD COLUMN samples_dropped INTEGER NOT NULL DEFAULT 0",
                                "ALTER TABLE trials ADD COLUMN events_dropped INTEGER NOT NULL DEFAULT 0",
                                "CREATE INDEX trials_by_session ON trials(session_id)",
                                "CREATE INDEX sessions_by_patient ON sessions(patient_id)",
                                "CREATE INDEX calibrations_by_session ON calibrations(session_id, kind)",
                            }};

const std::array<const Migration*, kLatestSchemaVersion> kMigrations{&kMigration1, &kMigration2};

Status apply(QSqlDatabase& db, const Migration& migration) {
  Transaction transaction(db);
  if (auto begun = transaction.begin(); !begun) {
    return begun;
  }
  QSqlQuery query(db);
  if (migration.version == 1) {
    auto made = exec(query,
                     "CREATE TABLE schema_migrations (version INTEGER PRIMARY KEY, description TEXT NOT "
                     "NULL, applied_at TEXT NOT NULL)");
    if (!made) {
      return made;
    }
  }
  for (const char* statement : migration.statements) {
    if (auto done = exec(query, statement); !done) {
      return Error{"migration " + std::to_string(migration.version) + ": " + done.error()};
    }
  }
  query.prepare("INSERT INTO schema_migrations (version, description, applied_at) VALUES (?, ?, ?)");
  query.addBindValue(migration.version);
  query.addBindValue(QString::fromUtf8(migration.description));
  query.addBindValue(isoText(QDateTime::currentDateTimeUtc()));
  if (auto done = exec(query); !done) {
    return done;
  }
  return transaction.commit();
}

}  // namespace

Result<int> schemaVersionOf(QSqlDatabase& db) {
  QSqlQuery query(db);
  auto listed = exec(query, "SELECT name FROM sqlite_master WHERE type = 'table'");
  if (!listed) {
    return Error{listed.error()};
  }
  bool anyTable = false;
  bool hasMigrations = false;
  while (query.next()) {
    anyTable = true;
    hasMigrations = hasMigrations || query.value(0).toString() == "schema_migrations";
  }
  if (!hasMigrations) {
    return anyTable ? -1 : 0;
  }
  auto read = exec(query, "SELECT COALESCE(MAX(version), 0) FROM schema_migrations");
  if (!read || !query.next()) {
    return Error{read ? "schema_migrations is unreadable" : read.error()};
  }
  return query.value(0).toInt();
}

Result<int> migrate(QSqlDatabase& db, int current, int target) {
  for (const Migration* migration : kMigrations) {
    if (migration->version > current && migration->version <= target) {
      if (auto applied = apply(db, *migration); !applied) {
        return Error{applied.error()};
      }
      current = migration->version;
    }
  }
  return current;
}

}  // namespace reachstim::storage
