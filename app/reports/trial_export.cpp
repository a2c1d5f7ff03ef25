#include "app/reports/trial_export.h"

#include "app/reports/task_success_text.h"
#include "app/reports/trial_files.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace reachstim::reports {

namespace {

QJsonValue timeOrNull(const QDateTime& time) {
  return time.isValid() ? QJsonValue(time.toUTC().toString(Qt::ISODateWithMs)) : QJsonValue();
}

}  // namespace

QJsonObject trialJson(const storage::TrialInfo& info) {
  QJsonObject o;
  o["trial_id"] = static_cast<qint64>(info.id);
  o["session_id"] = info.session_id > 0 ? QJsonValue(static_cast<qint64>(info.session_id)) : QJsonValue();
  o["subject"] = info.subject;
  o["trial"] = info.trial_number;
  o["task"] = info.task;
  o["outcome"] = QString::fromUtf8(trials::name(info.outcome));
  o["running"] = info.running;  // true only while a recorder still writes it
  o["started_at"] = timeOrNull(info.started_at);
  o["ended_at"] = timeOrNull(info.ended_at);
  o["end_s"] = info.end_s;
  o["samples"] = static_cast<qint64>(info.samples);
  o["events"] = static_cast<qint64>(info.events);
  o["movements"] = static_cast<qint64>(info.movements);
  o["samples_dropped"] = static_cast<qint64>(info.samples_dropped);
  o["events_dropped"] = static_cast<qint64>(info.events_dropped);
  return o;
}

Result<QJsonObject> exportTrial(storage::TrialStore& store, std::int64_t trialId, const QString& dir) {
  auto info = store.trialInfo(trialId);
  if (!info) {
    return Error{info.error()};
  }
  auto record = store.loadTrial(trialId);
  if (!record) {
    return Error{record.error()};
  }
  if (!QDir().mkpath(dir)) {
    return Error{"cannot create '" + dir.toStdString() + "'"};
  }
  const QDir out(dir);
  const std::vector<trials::TrialRecord> trials{*record};
  QString error;
  if (!writeMovementsCsv(out.filePath("movements.csv"), trials, &error) ||
      !writeTimeseriesCsv(out.filePath("timeseries.csv"), trials, &error) ||
      !writeEventsCsv(out.filePath("events.csv"), trials, &error)) {
    return Error{error.toStdString()};
  }
  QJsonObject json = trialJson(*info);
  const QJsonObject verdict = taskSuccessJson(*record);  // judged from the stored movements
  json["task_success"] = verdict["task_success"];
  json["task_success_detail"] = verdict;
  QFile file(out.filePath("trial.json"));
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      file.write(QJsonDocument(json).toJson(QJsonDocument::Indented)) < 0 || !file.flush()) {
    return Error{"cannot write '" + file.fileName().toStdString() + "': " + file.errorString().toStdString()};
  }
  file.close();
  json["files"] = QJsonArray{"movements.csv", "timeseries.csv", "events.csv", "trial.json"};
  return json;
}

}  // namespace reachstim::reports
