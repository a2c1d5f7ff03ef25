#include "app/storage/sql_helpers.h"

#include <QSqlError>

#include <cmath>
#include <limits>

namespace reachstim::storage {

namespace {

Error errorOf(const QSqlError& error, const QString& what) {
  QString text = error.databaseText().isEmpty() ? error.text() : error.databaseText();
  return Error{(text + " (" + what.left(80) + ")").toStdString()};
}

}  // namespace

Dialect dialectOf(const QSqlDatabase& db) {
  return db.driverName() == "QPSQL" ? Dialect::Postgres : Dialect::Sqlite;
}

Status exec(QSqlQuery& query, const QString& sql) {
  if (!query.exec(sql)) {
    return errorOf(query.lastError(), sql);
  }
  return Done{};
}

Status exec(QSqlQuery& query) {
  if (!query.exec()) {
    return errorOf(query.lastError(), query.lastQuery());
  }
  return Done{};
}

Status prepare(QSqlQuery& query, const QString& sql) {
  if (!query.prepare(sql)) {
    return errorOf(query.lastError(), sql);
  }
  return Done{};
}

Result<std::int64_t> execInsert(QSqlQuery& query) {
  if (auto done = exec(query); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return Error{"the insert returned no id (" + query.lastQuery().left(80).toStdString() + ")"};
  }
  const std::int64_t id = query.value(0).toLongLong();
  query.finish();
  return id;
}

Transaction::~Transaction() {
  if (open_) {
    QSqlQuery(db_).exec("ROLLBACK");
  }
}

Status Transaction::begin() {
  QSqlQuery query(db_);
  auto begun = exec(query, dialectOf(db_) == Dialect::Sqlite ? "BEGIN IMMEDIATE" : "BEGIN");
  open_ = begun.ok();
  return begun;
}

Status Transaction::commit() {
  QSqlQuery query(db_);
  auto committed = exec(query, "COMMIT");
  if (committed) {
    open_ = false;
  }
  return committed;  // on failure the destructor rolls back
}

QVariant isoText(const QDateTime& time) {
  if (!time.isValid()) {
    return QVariant(QMetaType::fromType<QString>());
  }
  return time.toUTC().toString(Qt::ISODateWithMs);
}

QDateTime fromIsoText(const QVariant& value) {
  if (value.isNull()) {
    return {};
  }
  return QDateTime::fromString(value.toString(), Qt::ISODateWithMs);
}

QVariant nullableReal(double value) {
  if (std::isnan(value)) {
    return QVariant(QMetaType::fromType<double>());
  }
  return value;
}

double realOrNaN(const QVariant& value) {
  return value.isNull() ? std::numeric_limits<double>::quiet_NaN() : value.toDouble();
}

}  // namespace reachstim::storage
