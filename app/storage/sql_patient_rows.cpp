// SqlTrialStore: patients, sessions and calibrations (the rows around the trials).
#include "app/storage/sql_helpers.h"
#include "app/storage/sql_trial_store.h"

#include <QJsonDocument>
#include <QSqlQuery>

namespace reachstim::storage {

namespace {

const char* const kPatientColumns = "SELECT id, code, notes, created_at FROM patients";
const char* const kSessionColumns =
    "SELECT id, patient_id, date, therapist, exoskeleton_notes, electrode_notes FROM sessions";
const char* const kCalibrationColumns =
    "SELECT c.id, c.session_id, c.kind, c.format_version, c.good, c.result_json, c.created_at FROM "
    "calibrations c";

QVariant idOrNull(std::int64_t id) {
  return id > 0 ? QVariant::fromValue(id) : QVariant(QMetaType::fromType<qlonglong>());
}

Patient readPatient(const QSqlQuery& q) {
  Patient p;
  p.id = q.value(0).toLongLong();
  p.code = q.value(1).toString();
  p.notes = q.value(2).toString();
  p.created_at = fromIsoText(q.value(3));
  return p;
}

SessionInfo readSession(const QSqlQuery& q) {
  SessionInfo s;
  s.id = q.value(0).toLongLong();
  s.patient_id = q.value(1).toLongLong();
  s.date = QDate::fromString(q.value(2).toString(), Qt::ISODate);
  s.therapist = q.value(3).toString();
  s.exoskeleton_notes = q.value(4).toString();
  s.electrode_notes = q.value(5).toString();
  return s;
}

Result<Calibration> readCalibration(const QSqlQuery& q) {
  Calibration c;
  c.id = q.value(0).toLongLong();
  c.session_id = q.value(1).toLongLong();
  c.kind = q.value(2).toString();
  c.format_version = q.value(3).toInt();
  c.good = q.value(4).toInt() != 0;
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(q.value(5).toString().toUtf8(), &parseError);
  if (!doc.isObject()) {
    return Error{"calibration " + std::to_string(c.id) +
                 " holds invalid JSON: " + parseError.errorString().toStdString()};
  }
  c.result = doc.object();
  c.created_at = fromIsoText(q.value(6));
  return c;
}

// Runs `sql` with one bound id.
Status selectById(QSqlQuery& query, const QString& sql, std::int64_t id) {
  if (auto prepared = prepare(query, sql); !prepared) {
    return prepared;
  }
  query.addBindValue(QVariant::fromValue(id));
  return exec(query);
}

// The text columns are NOT NULL DEFAULT '': a null QString (an unset field) binds as SQL NULL, which the
// default does not catch, so unset texts are stored as ''.
QString textOrEmpty(const QString& text) {
  return text.isNull() ? QString("") : text;
}

}  // namespace

Result<std::int64_t> SqlTrialStore::addPatient(const Patient& patient) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  if (patient.code.trimmed().isEmpty()) {
    return Error{"a patient needs a (pseudonymised) code"};
  }
  QSqlQuery query(db_);
  if (auto prepared =
          prepare(query, "INSERT INTO patients (code, notes, created_at) VALUES (?, ?, ?) RETURNING id");
      !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(patient.code.trimmed());
  query.addBindValue(textOrEmpty(patient.notes));
  query.addBindValue(
      isoText(patient.created_at.isValid() ? patient.created_at : QDateTime::currentDateTimeUtc()));
  auto id = execInsert(query);
  if (!id) {
    return Error{"cannot add patient '" + patient.code.toStdString() + "': " + id.error()};
  }
  return *id;
}

Result<std::optional<Patient>> SqlTrialStore::patientByCode(const QString& code) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto prepared = prepare(query, QString(kPatientColumns) + " WHERE code = ?"); !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(code.trimmed());
  if (auto done = exec(query); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return std::optional<Patient>{};
  }
  return std::optional<Patient>{readPatient(query)};
}

Result<Patient> SqlTrialStore::patientById(std::int64_t patientId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto done = selectById(query, QString(kPatientColumns) + " WHERE id = ?", patientId); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return Error{"no patient with id " + std::to_string(patientId)};
  }
  return readPatient(query);
}

Result<std::int64_t> SqlTrialStore::addSession(const SessionInfo& session) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto prepared = prepare(query,
                              "INSERT INTO sessions (patient_id, date, therapist, exoskeleton_notes, "
                              "electrode_notes) VALUES (?, ?, ?, ?, ?) RETURNING id");
      !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(idOrNull(session.patient_id));
  query.addBindValue((session.date.isValid() ? session.date : QDate::currentDate()).toString(Qt::ISODate));
  query.addBindValue(textOrEmpty(session.therapist));
  query.addBindValue(textOrEmpty(session.exoskeleton_notes));
  query.addBindValue(textOrEmpty(session.electrode_notes));
  auto id = execInsert(query);
  if (!id) {
    return Error{"cannot add the session: " + id.error()};
  }
  return *id;
}

Result<std::vector<SessionInfo>> SqlTrialStore::sessionsOf(std::int64_t patientId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto done =
          selectById(query, QString(kSessionColumns) + " WHERE patient_id = ? ORDER BY date, id", patientId);
      !done) {
    return Error{done.error()};
  }
  std::vector<SessionInfo> out;
  while (query.next()) {
    out.push_back(readSession(query));
  }
  return out;
}

Result<SessionInfo> SqlTrialStore::sessionById(std::int64_t sessionId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto done = selectById(query, QString(kSessionColumns) + " WHERE id = ?", sessionId); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return Error{"no session with id " + std::to_string(sessionId)};
  }
  return readSession(query);
}

Result<std::int64_t> SqlTrialStore::addCalibration(const Calibration& c) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  if (c.kind.isEmpty()) {
    return Error{"a calibration needs a kind"};
  }
  QSqlQuery query(db_);
  if (auto prepared =
          prepare(query,
                  "INSERT INTO calibrations (session_id, kind, format_version, good, result_json, "
                  "created_at) VALUES (?, ?, ?, ?, ?, ?) RETURNING id");
      !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(idOrNull(c.session_id));
  query.addBindValue(c.kind);
  query.addBindValue(c.format_version);
  query.addBindValue(c.good ? 1 : 0);
  query.addBindValue(QString::fromUtf8(QJsonDocument(c.result).toJson(QJsonDocument::Compact)));
  query.addBindValue(isoText(c.created_at.isValid() ? c.created_at : QDateTime::currentDateTimeUtc()));
  auto id = execInsert(query);
  if (!id) {
    return Error{"cannot store the calibration: " + id.error()};
  }
  return *id;
}

Result<std::optional<Calibration>> SqlTrialStore::lastGoodCalibration(std::int64_t patientId,
                                                                      const QString& kind) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto prepared =
          prepare(query, QString(kCalibrationColumns) +
                             " JOIN sessions s ON s.id = c.session_id WHERE s.patient_id = ? AND "
                             "c.kind = ? AND c.good = 1 ORDER BY c.created_at DESC, c.id DESC LIMIT 1");
      !prepared) {
    return Error{prepared.error()};
  }
  query.addBindValue(QVariant::fromValue(patientId));
  query.addBindValue(kind);
  if (auto done = exec(query); !done) {
    return Error{done.error()};
  }
  if (!query.next()) {
    return std::optional<Calibration>{};
  }
  auto c = readCalibration(query);
  if (!c) {
    return Error{c.error()};
  }
  return std::optional<Calibration>{*c};
}

Result<std::vector<Calibration>> SqlTrialStore::calibrationsOf(std::int64_t sessionId) {
  if (auto connected = ensureConnected(); !connected) {
    return Error{connected.error()};
  }
  QSqlQuery query(db_);
  if (auto done = selectById(query, QString(kCalibrationColumns) + " WHERE c.session_id = ? ORDER BY c.id",
                             sessionId);
      !done) {
    return Error{done.error()};
  }
  std::vector<Calibration> out;
  while (query.next()) {
    auto c = readCalibration(query);
    if (!c) {
      return Error{c.error()};
    }
    out.push_back(*c);
  }
  return out;
}

}  // namespace reachstim::storage
