#include "app/reports/session_export.h"

#include "app/reports/trial_export.h"
#include "app/reports/trial_files.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace reachstim::reports {

Result<SessionReport> loadSessionReport(storage::TrialStore& store, std::int64_t sessionId) {
  SessionReport report;
  auto session = store.sessionById(sessionId);
  if (!session) {
    return Error{session.error()};
  }
  report.session = *session;
  auto patient = store.patientById(session->patient_id);
  if (!patient) {
    return Error{patient.error()};
  }
  report.patient = *patient;
  auto calibrations = store.calibrationsOf(sessionId);
  if (!calibrations) {
    return Error{calibrations.error()};
  }
  report.calibrations = *calibrations;
  auto trials = store.trials(sessionId);
  if (!trials) {
    return Error{trials.error()};
  }
  for (const storage::TrialInfo& listed : *trials) {
    auto info = store.trialInfo(listed.id);
    auto record = info ? store.loadTrial(listed.id) : Result<trials::TrialRecord>(Error{info.error()});
    if (!record) {
      return Error{record.error()};
    }
    report.trials.push_back(*info);
    report.records.push_back(*record);
  }
  return report;
}

QJsonObject sessionJson(const SessionReport& report) {
  QJsonObject o;
  o["session_id"] = static_cast<qint64>(report.session.id);
  o["date"] = report.session.date.toString(Qt::ISODate);
  o["therapist"] = report.session.therapist;
  o["exoskeleton_notes"] = report.session.exoskeleton_notes;
  o["electrode_notes"] = report.session.electrode_notes;
  o["patient_id"] = static_cast<qint64>(report.patient.id);
  o["patient_code"] = report.patient.code;
  QJsonArray calibrations;
  for (const storage::Calibration& c : report.calibrations) {
    calibrations.append(QJsonObject{{"calibration_id", static_cast<qint64>(c.id)},
                                    {"kind", c.kind},
                                    {"format_version", c.format_version},
                                    {"good", c.good},
                                    {"created_at", c.created_at.toUTC().toString(Qt::ISODateWithMs)}});
  }
  o["calibrations"] = calibrations;
  QJsonArray trials;
  for (const storage::TrialInfo& t : report.trials) {
    trials.append(trialJson(t));
  }
  o["trials"] = trials;
  return o;
}

Result<QJsonObject> exportSession(storage::TrialStore& store, std::int64_t sessionId, const QString& dir) {
  auto report = loadSessionReport(store, sessionId);
  if (!report) {
    return Error{report.error()};
  }
  if (!QDir().mkpath(dir)) {
    return Error{"cannot create '" + dir.toStdString() + "'"};
  }
  const QDir out(dir);
  QString error;
  if (!writeMovementsCsv(out.filePath("movements.csv"), report->records, &error) ||
      !writeTimeseriesCsv(out.filePath("timeseries.csv"), report->records, &error) ||
      !writeEventsCsv(out.filePath("events.csv"), report->records, &error)) {
    return Error{error.toStdString()};
  }
  QJsonObject json = sessionJson(*report);
  QFile file(out.filePath("session.json"));
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      file.write(QJsonDocument(json).toJson(QJsonDocument::Indented)) < 0 || !file.flush()) {
    return Error{"cannot write '" + file.fileName().toStdString() + "': " + file.errorString().toStdString()};
  }
  file.close();
  json["files"] = QJsonArray{"movements.csv", "timeseries.csv", "events.csv", "session.json"};
  return json;
}

}  // namespace reachstim::reports
