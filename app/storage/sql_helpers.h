#pragma once
// Small helpers that turn Qt SQL's bool + lastError() into Status, and the value conversions every
// table shares (wall-clock text, NaN <-> NULL). Internal to app/storage.

#include "app/storage/storage_types.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QVariant>

namespace reachstim::storage {

// The two SQL dialects the stores speak: the QSQLITE file and the QPSQL server.
enum class Dialect { Sqlite, Postgres };
// Any thread; not RT-safe. From the connection's driver.
Dialect dialectOf(const QSqlDatabase& db);

// Owning thread of the query; not RT-safe. Runs `sql` directly.
Status exec(QSqlQuery& query, const QString& sql);
// Owning thread of the query; not RT-safe. Runs the prepared statement with its bound values.
Status exec(QSqlQuery& query);
// Owning thread of the query; not RT-safe.
Status prepare(QSqlQuery& query, const QString& sql);
// Owning thread of the query; not RT-safe. Runs a prepared "INSERT ... RETURNING id" (both dialects:
// QPSQL has no lastInsertId for tables without OIDs) and returns the id.
Result<std::int64_t> execInsert(QSqlQuery& query);

// A write transaction that rolls back unless committed. On SQLite it takes the write lock at once
// (BEGIN IMMEDIATE: a second writer waits for the busy timeout instead of failing half-way); the server
// has row-level locking and takes what it needs statement by statement.
class Transaction {
 public:
  explicit Transaction(QSqlDatabase& db) : db_(db) {}
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();

  // Owning thread of the database; not RT-safe.
  Status begin();
  // Owning thread of the database; not RT-safe.
  Status commit();

 private:
  QSqlDatabase& db_;
  bool open_ = false;
};

// Any thread; not RT-safe. ISO 8601 UTC with milliseconds; an invalid time becomes NULL.
QVariant isoText(const QDateTime& time);
QDateTime fromIsoText(const QVariant& value);
// Any thread; not RT-safe. NaN is stored as NULL (SQLite has no NaN) and read back as NaN.
QVariant nullableReal(double value);
double realOrNaN(const QVariant& value);

}  // namespace reachstim::storage
