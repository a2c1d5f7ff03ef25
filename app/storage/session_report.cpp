#include "app/storage/session_report.h"

#include <QJsonArray>

#include <cmath>

namespace reachstim::storage {

namespace {

constexpr int kMaxCalibrationValues = 12;  // a summary, not the whole JSON
constexpr int kMaxArrayItems = 8;

QString number(double value, int decimals) {
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QString("-");
}

QString cm(double metres) {
  return number(100.0 * metres, 1);
}

// Top-level numbers, strings, booleans and short numeric arrays of a calibration result.
QStringList calibrationValues(const QJsonObject& result) {
  QStringList out;
  for (auto it = result.begin(); it != result.end() && out.size() < kMaxCalibrationValues; ++it) {
    const QJsonValue v = it.value();
    QString text;
    if (v.isDouble()) {
      text = QString::number(v.toDouble(), 'g', 6);
    } else if (v.isString()) {
      text = v.toString();
    } else if (v.isBool()) {
      text = v.toBool() ? "yes" : "no";
    } else if (v.isArray()) {
      QStringList items;
      const QJsonArray a = v.toArray();
      for (int i = 0; i < a.size() && i < kMaxArrayItems; ++i) {
        items << (a[i].isDouble() ? QString::number(a[i].toDouble(), 'g', 4) : QString("..."));
      }
      text = "[" + items.join(", ") + (a.size() > kMaxArrayItems ? ", ...]" : "]");
    } else {
      text = "{...}";
    }
    out << it.key() + " = " + text;
  }
  return out;
}

}  // namespace

QString sessionReportTitle(const SessionReport& report) {
  return QString("ReachStim session %1, patient %2")
      .arg(report.session.date.toString(Qt::ISODate), report.patient.code);
}

std::vector<ReportSection> sessionReportSections(const SessionReport& report) {
  std::vector<ReportSection> sections;

  ReportSection session;
  session.heading = "Patient and session";
  session.lines << "Patient: " + report.patient.code
                << "Session: " + QString::number(report.session.id) + " on " +
                       report.session.date.toString(Qt::ISODate)
                << "Therapist: " + report.session.therapist
                << "Exoskeleton: " + report.session.exoskeleton_notes
                << "Electrodes: " + report.session.electrode_notes;
  if (!report.patient.notes.isEmpty()) {
    session.lines << "Notes: " + report.patient.notes;
  }
  sections.push_back(session);

  ReportSection calibration;
  calibration.heading = "Calibration";
  if (report.calibrations.empty()) {
    calibration.lines << "No calibration stored with this session.";
  }
  for (const Calibration& c : report.calibrations) {
    calibration.lines << QString("%1 (format %2, %3, %4)")
                             .arg(c.kind)
                             .arg(c.format_version)
                             .arg(c.good ? "accepted" : "rejected")
                             .arg(c.created_at.toUTC().toString("yyyy-MM-dd HH:mm 'UTC'"));
    for (const QString& value : calibrationValues(c.result)) {
      calibration.lines << "    " + value;
    }
  }
  sections.push_back(calibration);

  ReportSection trials;
  trials.heading = "Trials";
  trials.tableHeader = QStringList{"trial", "task", "outcome", "duration s", "movements", "samples", "lost"};
  for (const TrialInfo& t : report.trials) {
    trials.tableRows.push_back({QString::number(t.trial_number), t.task, session::toString(t.outcome),
                                number(t.end_s, 1), QString::number(t.movements), QString::number(t.samples),
                                QString::number(t.samples_dropped + t.events_dropped)});
  }
  if (report.trials.empty()) {
    trials.lines << "No trial recorded in this session.";
  }
  sections.push_back(trials);

  for (std::size_t i = 0; i < report.records.size(); ++i) {
    const session::TrialRecord& r = report.records[i];
    ReportSection movements;
    movements.heading = QString("Trial %1: %2 (%3)")
                            .arg(r.trial)
                            .arg(QString::fromStdString(r.task), session::toString(r.outcome));
    movements.tableHeader =
        QStringList{"movement", "duration s", "error exo cm", "error tracker cm", "slips", "outcome"};
    for (const session::MovementResult& m : r.movements) {
      movements.tableRows.push_back({QString::fromStdString(m.name), number(m.active_s, 2),
                                     cm((m.exo_g - m.target_g).norm()),
                                     m.tracker_valid ? cm((m.tracker_g - m.target_g).norm()) : QString("-"),
                                     QString::number(m.slips), session::toString(m.outcome)});
    }
    if (r.movements.empty()) {
      movements.lines << "No movement finished.";
    }
    sections.push_back(movements);
  }
  return sections;
}

}  // namespace reachstim::storage
