#include "app/storage/sql_trial_store.h"

#include "app/storage/database_file.h"
#include "app/storage/schema.h"
#include "app/storage/sql_helpers.h"
#include "app/storage/trial_rows.h"

#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>

#include <array>
#include <atomic>

namespace reachstim::storage {

namespace {

constexpr int kBusyTimeoutMs = 5000;  // a second writer (GUI edit during a recording) waits this long

QString newConnectionName() {
  static std::atomic<int> counter{0};
  return QString("reachstim-storage-%1").arg(counter.fetch_add(1));
}

std::string quoted(const QString& path) {
  return "'" + displayLocation(path).toStdString() + "'";
}

const char* const kTrialColumns =
    "SELECT id, COALESCE(session_id, 0), subject, trial_number, task, started_at, ended_at, running, "
    "outcome, COALESCE(end_s, 0), samples_dropped, events_dropped FROM trials";

Result<TrialInfo> readTrialRow(const QSqlQuery& q) {
  TrialInfo t;
  t.id = q.value(0).toLongLong();
  t.session_id = q.value(1).toLongLong();
  t.subject = q.value(2).toString();
  t.trial_number = q.value(3).toInt();
  t.task = q.value(4).toString();
  t.started_at = fromIsoText(q.value(5));
  t.ended_at = fromIsoText(q.value(6));
  t.running = q.value(7).toInt() != 0;
  const auto outcome = trialOutcomeFromText(q.value(8).toString());
  if (!outcome) {
    return Error{"trial " + std::to_string(t.id) + " has an unknown outcome"};
  }
  t.outcome = *outcome;
  t.end_s = q.value(9).toDouble();
  t.samples_dropped = q.value(10).toULongLong();
  t.events_dropped = q.value(11).toULongLong();
  t.samples = t.events = t.movements = -1;  // counted by trialInfo() only
  return t;
}

}  // namespace

SqlTrialStore::SqlTrialStore(QString path, QString connection)
    : path_(std::move(path)), connection_(std::move(connection)) {}

SqlTrialStore::~SqlTrialStore() {
  if (db_.isValid()) {
    db_.close();
  }
  db_ = QSqlDatabase();  // the last handle must be gone before removeDatabase()
  QSqlDatabase::removeDatabase(connection_);
  if (registered_) {
    OpenFiles::release(path_);
  }
}

Result<std::unique_ptr<SqlTrialStore>> SqlTrialStore::open(const QString& path, const OpenOptions& options) {
  if (path.isEmpty()) {
    return Error{"no database path given"};
  }
  const bool readOnly = options.mode == OpenMode::ReadOnly;
  if (isServerUrl(path)) {
    std::unique_ptr<SqlTrialStore> store(new SqlTrialStore(path, newConnectionName()));
    store->dialect_ = Dialect::Postgres;
    store->readOnly_ = readOnly;
    if (auto connected = store->connectServer(); !connected) {
      return Error{connected.error()};
    }
    if (auto ready = store->openSchema(options); !ready) {
      return Error{ready.error()};
    }
    return store;
  }
  if (readOnly && !QFileInfo::exists(path)) {
    return Error{"no database at " + quoted(path)};
  }
  if (!readOnly) {
    if (auto writable = checkWritable(path); !writable) {
      return Error{writable.error()};
    }
  }
  if (auto acquired = OpenFiles::acquire(path); !acquired) {
    return Error{acquired.error()};
  }
  std::unique_ptr<SqlTrialStore> store(new SqlTrialStore(path, newConnectionName()));
  store->registered_ = true;
  store->readOnly_ = readOnly;
  if (auto configured = store->openFile(); !configured) {
    return Error{configured.error()};
  }
  if (auto ready = store->openSchema(options); !ready) {
    return Error{ready.error()};
  }
  if (options.max_page_count > 0 && !readOnly) {
    QSqlQuery query(store->db_);
    if (auto done = exec(query, QString("PRAGMA max_page_count = %1").arg(options.max_page_count)); !done) {
      return Error{done.error()};
    }
  }
  return store;
}

std::string SqlTrialStore::quotedLocation() const {
  return quoted(path_);
}

// The SQLite connection: the file checks were made by open().
Status SqlTrialStore::openFile() {
  db_ = QSqlDatabase::addDatabase("QSQLITE", connection_);
  if (!db_.isValid()) {
    return Error{"the Qt SQLite driver (QSQLITE) is not available"};
  }
  db_.setDatabaseName(path_);
  QString connectOptions = QString("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs);
  if (readOnly_) {
    connectOptions += ";QSQLITE_OPEN_READONLY";
  }
  db_.setConnectOptions(connectOptions);
  if (!db_.open()) {
    return Error{"cannot open " + quoted(path_) + ": " + db_.lastError().text().toStdString()};
  }
  return Done{};
}

// Both dialects: read the version, refuse what is foreign or newer, then (read-write) migrate and recover.
Status SqlTrialStore::openSchema(const OpenOptions& options) {
  // Reading the schema is the first access: a damaged file fails here, before anything is written.
  auto version = schemaVersionOf(db_);
  if (!version) {
    return Error{"cannot read " + quoted(path_) + " (" + version.error() + "); it was left untouched"};
  }
  if (*version < 0) {
    return Error{quoted(path_) +
                 " holds tables of another program (no schema_migrations); it was left "
                 "untouched"};
  }
  version_ = *version;
  const auto newer = [&] {
    return Error{quoted(path_) + " was written by a newer ReachStim (schema " + std::to_string(version_) +
                 ", this one knows " + std::to_string(kLatestSchemaVersion) + "); it was left untouched"};
  };
  if (version_ > kLatestSchemaVersion && !readOnly_) {
    return newer();
  }
  if (readOnly_) {
    return Done{};
  }
  QSqlQuery query(db_);
  if (dialect_ == Dialect::Sqlite) {
    if (auto wal = exec(query, "PRAGMA journal_mode = WAL");
        !wal || !query.next() || query.value(0).toString().toLower() != "wal") {
      return Error{"cannot switch " + quoted(path_) + " to WAL mode" + (wal ? "" : ": " + wal.error())};
    }
    for (const char* pragma : {"PRAGMA synchronous = NORMAL", "PRAGMA foreign_keys = ON"}) {
      if (auto done = exec(query, pragma); !done) {
        return done;
      }
    }
  } else {
    // Two workstations starting together: one migrates, the other waits and then finds the new version.
    if (auto locked = exec(query, QString("SELECT pg_advisory_lock(%1, 0)").arg(kServerLockClass)); !locked) {
      return locked;
    }
    version = schemaVersionOf(db_);
    if (!version) {
      return Error{version.error()};
    }
    version_ = *version;
  }
  const int target = options.target_version < 0 ? kLatestSchemaVersion : options.target_version;
  const bool tooNew = version_ > kLatestSchemaVersion;  // another workstation upgraded meanwhile
  auto migrated = tooNew ? Result<int>(version_) : migrate(db_, version_, target);
  if (dialect_ == Dialect::Postgres) {
    exec(query, QString("SELECT pg_advisory_unlock(%1, 0)").arg(kServerLockClass));
  }
  if (tooNew) {
    return newer();
  }
  if (!migrated) {
    return Error{"upgrading " + quoted(path_) + " failed (nothing of it was kept): " + migrated.error()};
  }
  version_ = *migrated;
  return recoverDeadRecordings();
}

Status SqlTrialStore::recoverDeadRecordings() {
  if (dialect_ == Dialect::Postgres) {
    return recoverDeadServerRecordings();
  }
  auto lock = RecordingLock::tryExclusive(path_);
  if (!lock) {
    return Done{};  // a live recorder holds it: its running trial is not dead; try again next open
  }
  Transaction transaction(db_);
  if (auto begun = transaction.begin(); !begun) {
    return begun;
  }
  QSqlQuery query(db_);
  auto updated = exec(query,
                      "UPDATE trials SET running = 0, outcome = 'interrupted', end_s = (SELECT MAX(time_s) "
                      "FROM samples WHERE samples.trial_id = trials.id) WHERE running = 1");
  if (!updated) {
    return updated;
  }
  recovered_ = query.numRowsAffected();
  return transaction.commit();
}

Result<std::int64_t> SqlTrialStore::beginTrial(const TrialStart& start) {
  if (dialect_ == Dialect::Sqlite && !recordingLock_) {
    auto lock = RecordingLock::shared(path_);
    if (!lock) {
      return Error{lock.error()};
    }
    recordingLock_ = std::move(lock.value());
  }
  if (auto reconnected = reconnectIfLost(); !reconnected) {
    return Error{reconnected.error()};
  }
  // On the server the row and its lock become visible together: no open elsewhere can see the trial
  // running without its lock and take it for dead.
  Transaction transaction(db_);
  auto inserted = [&]() -> Result<std::int64_t> {
    if (auto begun = transaction.begin(); !begun) {
      return Error{begun.error()};
    }
    QSqlQuery query(db_);
    if (auto prepared = prepare(query,
                                "INSERT INTO trials (session_id, subject, trial_number, task, started_at, "
                                "running, outcome) VALUES (?, ?, ?, ?, ?, 1, 'interrupted') RETURNING id");
        !prepared) {
      return Error{prepared.error()};
    }
    query.addBindValue(start.session_id > 0 ? QVariant::fromValue(start.session_id)
                                            : QVariant(QMetaType::fromType<qlonglong>()));
    query.addBindValue(start.subject);
    query.addBindValue(start.trial_number);
    query.addBindValue(start.task);
    query.addBindValue(isoText(start.started_at));
    auto id = execInsert(query);
    if (!id) {
      return id;
    }
    if (dialect_ == Dialect::Postgres) {
      if (auto locked = lockTrial(*id); !locked) {
        return Error{locked.error()};
      }
    }
    if (auto committed = transaction.commit(); !committed) {
      if (dialect_ == Dialect::Postgres) {
        unlockTrial(*id);
      }
      return Error{committed.error()};
    }
    return id;
  }();
  if (!inserted) {
    noteFailure();
    if (openTrials_ == 0) {
      recordingLock_.reset();
    }
    return Error{"cannot start the trial in " + quoted(path_) + ": " + inserted.error()};
  }
  const std::int64_t id = *inserted;
  ++openTrials_;
  nextSeq_[id] = {0, 0};
  return id;
}

Result<std::pair<std::int64_t, std::int64_t>> SqlTrialStore::nextSequence(std::int64_t trialId) {
  if (auto it = nextSeq_.find(trialId); it != nextSeq_.end()) {
    return it->second;
  }
  auto info = trialInfo(trialId);
  if (!info) {
    return Error{info.error()};
  }
  if (!info->running) {
    return Error{"trial " + std::to_string(trialId) + " is closed"};
  }
  std::pair<std::int64_t, std::int64_t> next{info->samples, info->events};
  nextSeq_[trialId] = next;
  return next;
}

Status SqlTrialStore::appendTelemetry(std::int64_t trialId, std::span<const TelemetryRecord> samples,
                                      std::span<const Event> events) {
  if (samples.empty() && events.empty()) {
    return Done{};
  }
  if (auto reconnected = reconnectIfLost(); !reconnected) {
    return reconnected;
  }
  auto next = nextSequence(trialId);
  if (!next) {
    return Error{next.error()};
  }
  if (reconnected_) {
    // The connection broke during the last try: its COMMIT may have reached the server.
    auto stored = alreadyStored(trialId, samples.size(), events.size());
    if (!stored) {
      noteFailure();
      return Error{stored.error()};
    }
    reconnected_ = false;
    if (*stored) {
      return Done{};
    }
    next = nextSequence(trialId);
  }
  auto written = writeTelemetry(trialId, *next, samples, events);
  if (!written) {
    noteFailure();
    return written;
  }
  nextSeq_[trialId] = {next->first + static_cast<std::int64_t>(samples.size()),
                       next->second + static_cast<std::int64_t>(events.size())};
  return Done{};
}

Status SqlTrialStore::writeTelemetry(std::int64_t trialId, std::pair<std::int64_t, std::int64_t> next,
                                     std::span<const TelemetryRecord> samples,
                                     std::span<const Event> events) {
  Transaction transaction(db_);
  if (auto begun = transaction.begin(); !begun) {
    return begun;
  }
  QSqlQuery query(db_);
  if (!samples.empty()) {
    if (auto prepared = prepare(query, kInsertSampleSql); !prepared) {
      return prepared;
    }
    std::int64_t seq = next.first;
    for (const TelemetryRecord& sample : samples) {
      bindSample(query, trialId, seq++, sample);
      if (auto done = exec(query); !done) {
        return done;
      }
    }
  }
  if (!events.empty()) {
    if (auto prepared = prepare(query, kInsertEventSql); !prepared) {
      return prepared;
    }
    std::int64_t seq = next.second;
    for (const Event& event : events) {
      bindEvent(query, trialId, seq++, event);
      if (auto done = exec(query); !done) {
        return done;
      }
    }
  }
  query.finish();
  return transaction.commit();
}

Status SqlTrialStore::finishTrial(std::int64_t trialId, const TrialEnd& end) {
  if (auto reconnected = reconnectIfLost(); !reconnected) {
    return reconnected;
  }
  auto closed = closeTrial(trialId, end);
  if (!closed) {
    noteFailure();
    return closed;
  }
  if (dialect_ == Dialect::Postgres) {
    unlockTrial(trialId);
  }
  if (nextSeq_.erase(trialId) > 0 && --openTrials_ == 0) {
    recordingLock_.reset();
  }
  return Done{};
}

Status SqlTrialStore::closeTrial(std::int64_t trialId, const TrialEnd& end) {
  Transaction transaction(db_);
  if (auto begun = transaction.begin(); !begun) {
    return begun;
  }
  QSqlQuery query(db_);
  if (auto prepared = prepare(query, kInsertMovementSql); !prepared) {
    return prepared;
  }
  for (std::size_t i = 0; i < end.movements.size(); ++i) {
    bindMovement(query, trialId, static_cast<int>(i), end.movements[i]);
    if (auto done = exec(query); !done) {
      return done;
    }
  }
  auto prepared = prepare(query,
                          "UPDATE trials SET running = 0, outcome = ?, ended_at = ?, end_s = (SELECT "
                          "MAX(time_s) FROM samples WHERE trial_id = ?), samples_dropped = ?, events_dropped "
                          "= ? WHERE id = ? AND running = 1");
  if (!prepared) {
    return prepared;
  }
  query.addBindValue(QString::fromUtf8(trials::name(end.outcome)));
  query.addBindValue(isoText(end.ended_at));
  query.addBindValue(QVariant::fromValue(trialId));
  query.addBindValue(QVariant::fromValue(static_cast<qulonglong>(end.samples_dropped)));
  query.addBindValue(QVariant::fromValue(static_cast<qulonglong>(end.events_dropped)));
  query.addBindValue(QVariant::fromValue(trialId));
  if (auto done = exec(query); !done) {
    return done;
  }
  if (query.numRowsAffected() != 1) {
    return Error{"trial " + std::to_string(trialId) + " is not running (finished or marked interrupted)"};
  }
  return transaction.commit();
}

Status SqlTrialStore::makeDurable() {
  if (dialect_ == Dialect::Postgres) {
    return Done{};  // a server commit is durable when it returns
  }
  QSqlQuery query(db_);
  return exec(query, "PRAGMA wal_checkpoint(PASSIVE)");
}

Result<std::vector<TrialInfo>> SqlTrialStore::trials(std::int64_t sessionId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  const QString sql =
      QString(kTrialColumns) + (sessionId > 0 ? " WHERE session_id = ? ORDER BY id" : " ORDER BY id");
  if (auto prepared = prepare(query, sql); !prepared) {
    return Error{prepared.error()};
  }
  if (sessionId > 0) {
    query.addBindValue(QVariant::fromValue(sessionId));
  }
  if (auto done = exec(query); !done) {
    return Error{done.error()};
  }
  std::vector<TrialInfo> out;
  while (query.next()) {
    auto row = readTrialRow(query);
    if (!row) {
      return Error{row.error()};
    }
    out.push_back(*row);
  }
  return out;
}

Result<TrialInfo> SqlTrialStore::trialInfo(std::int64_t trialId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto prepared = prepare(query, QString(kTrialColumns) + " WHERE id = ?"); !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(QVariant::fromValue(trialId));
  if (auto done = exec(query); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return Error{"no trial with id " + std::to_string(trialId)};
  }
  auto info = readTrialRow(query);
  if (!info) {
    return info;
  }
  const std::array<std::pair<const char*, std::int64_t*>, 3> counts{{{"samples", &info.value().samples},
                                                                     {"events", &info.value().events},
                                                                     {"movements", &info.value().movements}}};
  for (auto [table, count] : counts) {
    QSqlQuery counter(db_);
    prepare(counter, QString("SELECT COUNT(*) FROM %1 WHERE trial_id = ?").arg(table));
    counter.addBindValue(QVariant::fromValue(trialId));
    if (auto done = exec(counter); !done || !counter.next()) {
      return Error{done ? std::string("cannot count ") + table : done.error()};
    }
    *count = counter.value(0).toLongLong();
  }
  return info;
}

Result<trials::TrialRecord> SqlTrialStore::loadTrial(std::int64_t trialId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  auto info = trialInfo(trialId);
  if (!info) {
    return Error{info.error()};
  }
  trials::TrialRecord record;
  record.subject = info->subject.toStdString();
  record.trial = info->trial_number;
  record.task = info->task.toStdString();
  record.outcome = info->outcome;
  record.samples.reserve(static_cast<std::size_t>(info->samples));
  record.events.reserve(static_cast<std::size_t>(info->events));
  QSqlQuery query(db_);
  query.setForwardOnly(true);  // large result sets: do not cache rows twice
  const auto select = [&](const char* sql) -> Status {
    if (auto prepared = prepare(query, sql); !prepared) {
      return prepared;
    }
    query.addBindValue(QVariant::fromValue(trialId));
    return exec(query);
  };
  if (auto done = select(kSelectSamplesSql); !done) {
    return Error{done.error()};
  }
  while (query.next()) {
    record.samples.push_back(readSample(query));
  }
  if (auto done = select(kSelectEventsSql); !done) {
    return Error{done.error()};
  }
  while (query.next()) {
    auto event = readEvent(query);
    if (!event) {
      return Error{"trial " + std::to_string(trialId) + ": " + event.error()};
    }
    record.events.push_back(*event);
  }
  if (auto done = select(kSelectMovementsSql); !done) {
    return Error{done.error()};
  }
  while (query.next()) {
    auto movement = readMovement(query);
    if (!movement) {
      return Error{"trial " + std::to_string(trialId) + ": " + movement.error()};
    }
    record.movements.push_back(*movement);
  }
  return record;
}

Result<std::int64_t> SqlTrialStore::lastTrialId() {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto done = exec(query, "SELECT MAX(id) FROM trials"); !done) {
    return Error{done.error()};
  }
  if (!query.next() || query.value(0).isNull()) {
    return Error{"the database holds no trial"};
  }
  return query.value(0).toLongLong();
}

Result<QStringList> SqlTrialStore::integrityCheck() {
  QSqlQuery query(db_);
  if (dialect_ == Dialect::Postgres) {
    QStringList problems;
    for (const char* table : {"schema_migrations", "patients", "sessions", "calibrations", "trials",
                              "samples", "events", "movements"}) {
      if (auto done = exec(query, QString("SELECT COUNT(*) FROM %1").arg(table)); !done) {
        problems << QString::fromStdString(done.error());
      }
    }
    return problems.isEmpty() ? QStringList{"ok"} : problems;
  }
  if (auto done = exec(query, "PRAGMA integrity_check"); !done) {
    return Error{done.error()};
  }
  QStringList problems;
  while (query.next()) {
    problems << query.value(0).toString();
  }
  return problems;
}

}  // namespace reachstim::storage
