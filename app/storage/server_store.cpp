// SqlTrialStore on a PostgreSQL server: the connection, the advisory locks that tell a live recording
// from a dead one, and reconnecting after the connection broke.
#include "app/storage/sql_trial_store.h"

#include <QSqlError>
#include <QSqlQuery>

#include <vector>

namespace reachstim::storage {

namespace {

// libpq options (Qt passes them on): a connection attempt gives up after 3 s, and a peer that vanished
// without closing the socket (a pulled cable) is noticed within about 10 s instead of the kernel's hours.
const char* const kConnectOptions =
    "connect_timeout=3;application_name=reachstim;keepalives_idle=5;keepalives_interval=2;"
    "keepalives_count=2;tcp_user_timeout=10000";

// The advisory lock's second key is a 4-byte integer.
int lockKey(std::int64_t trialId) {
  return static_cast<int>(trialId % 2147483647);
}

std::string lastErrorText(const QSqlDatabase& db) {
  const QSqlError error = db.lastError();
  const QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText();
  return text.simplified().toStdString();
}

}  // namespace

Status SqlTrialStore::connectServer() {
  auto address = parseServerUrl(path_);
  if (!address) {
    return Error{address.error()};
  }
  db_ = QSqlDatabase::addDatabase("QPSQL", connection_);
  if (!db_.isValid()) {
    return Error{"the Qt PostgreSQL driver (QPSQL, Debian package libqt6sql6-psql) is not available"};
  }
  db_.setHostName(address->host);
  db_.setPort(address->port);
  db_.setUserName(address->user);
  db_.setPassword(address->password);
  db_.setDatabaseName(address->database);
  db_.setConnectOptions(kConnectOptions);
  if (!db_.open()) {
    return Error{"cannot connect to " + quotedLocation() + ": " + lastErrorText(db_)};
  }
  return setUpSession();
}

Status SqlTrialStore::setUpSession() {
  QSqlQuery query(db_);
  if (auto quiet = exec(query, "SET client_min_messages = warning"); !quiet || !readOnly_) {
    return quiet;
  }
  // The server itself then refuses any write of this connection.
  return exec(query, "SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY");
}

Status SqlTrialStore::ensureConnected() {
  if (dialect_ != Dialect::Postgres) {
    return Done{};
  }
  if (!connectionLost_) {
    QSqlQuery ping(db_);
    if (ping.exec("SELECT 1")) {
      return Done{};
    }
    connectionLost_ = true;
  }
  return reconnectIfLost();
}

Status SqlTrialStore::recoverDeadServerRecordings() {
  QSqlQuery query(db_);
  if (auto listed = exec(query, "SELECT id FROM trials WHERE running = 1 ORDER BY id"); !listed) {
    return listed;
  }
  std::vector<std::int64_t> running;
  while (query.next()) {
    running.push_back(query.value(0).toLongLong());
  }
  for (std::int64_t id : running) {
    // A live recorder's connection holds this lock; getting it means that connection is gone.
    const QString key = QString("%1, %2").arg(kServerLockClass).arg(lockKey(id));
    if (auto tried = exec(query, "SELECT pg_try_advisory_lock(" + key + ")"); !tried || !query.next()) {
      return tried ? Error{"cannot try the lock of trial " + std::to_string(id)} : tried;
    }
    if (!query.value(0).toBool()) {
      continue;
    }
    auto marked = prepare(query,
                          "UPDATE trials SET running = 0, outcome = 'interrupted', end_s = (SELECT "
                          "MAX(time_s) FROM samples WHERE samples.trial_id = trials.id) WHERE id = ? AND "
                          "running = 1");
    if (marked) {
      query.addBindValue(QVariant::fromValue(id));
      marked = exec(query);
    }
    if (marked) {
      recovered_ += query.numRowsAffected();
    }
    QSqlQuery(db_).exec("SELECT pg_advisory_unlock(" + key + ")");
    if (!marked) {
      return marked;
    }
  }
  return Done{};
}

Status SqlTrialStore::lockTrial(std::int64_t trialId) {
  QSqlQuery query(db_);
  auto locked =
      exec(query, QString("SELECT pg_advisory_lock(%1, %2)").arg(kServerLockClass).arg(lockKey(trialId)));
  if (locked) {
    lockedTrials_.insert(trialId);
  }
  return locked;
}

void SqlTrialStore::unlockTrial(std::int64_t trialId) {
  QSqlQuery query(db_);
  query.exec(QString("SELECT pg_advisory_unlock(%1, %2)").arg(kServerLockClass).arg(lockKey(trialId)));
  lockedTrials_.erase(trialId);
}

void SqlTrialStore::noteFailure() {
  if (dialect_ != Dialect::Postgres) {
    return;
  }
  QSqlQuery ping(db_);
  connectionLost_ = !db_.isOpen() || !ping.exec("SELECT 1");
}

Status SqlTrialStore::reconnectIfLost() {
  if (dialect_ != Dialect::Postgres || !connectionLost_) {
    return Done{};
  }
  db_.close();
  if (!db_.open()) {
    return Error{"the server " + quotedLocation() + " cannot be reached: " + lastErrorText(db_)};
  }
  if (auto set = setUpSession(); !set) {
    return set;
  }
  QSqlQuery query(db_);
  const std::set<std::int64_t> open = lockedTrials_;
  for (std::int64_t id : open) {
    if (auto locked = lockTrial(id); !locked) {
      return locked;
    }
    // While this workstation was away another one may have taken its trial for dead; it is alive.
    if (auto prepared = prepare(query, "UPDATE trials SET running = 1 WHERE id = ? AND ended_at IS NULL");
        !prepared) {
      return prepared;
    }
    query.addBindValue(QVariant::fromValue(id));
    if (auto reclaimed = exec(query); !reclaimed) {
      return reclaimed;
    }
  }
  connectionLost_ = false;
  reconnected_ = true;
  return Done{};
}

Result<bool> SqlTrialStore::alreadyStored(std::int64_t trialId, std::size_t samples, std::size_t events) {
  const auto expected = nextSeq_[trialId];
  nextSeq_.erase(trialId);
  auto info = trialInfo(trialId);  // the counts on the server
  if (!info) {
    return Error{info.error()};
  }
  nextSeq_[trialId] = {info->samples, info->events};
  if (info->samples == expected.first && info->events == expected.second) {
    return false;
  }
  if (info->samples == expected.first + static_cast<std::int64_t>(samples) &&
      info->events == expected.second + static_cast<std::int64_t>(events)) {
    return true;
  }
  return Error{"trial " + std::to_string(trialId) + " holds " + std::to_string(info->samples) +
               " samples on the server, this recorder expected " + std::to_string(expected.first)};
}

}  // namespace reachstim::storage
