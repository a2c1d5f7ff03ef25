#include "app/reports/session_report.h"

#include "app/bedside/files/calibration_json.h"
#include "app/reports/report_text.h"
#include "app/reports/task_success_text.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace reachstim::reports {

namespace {

constexpr int kMaxCalibrationValues = 16;  // a summary, not the whole JSON
constexpr int kMaxArrayItems = 8;

QString number(double value, int decimals) {
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QString("-");
}

QString cm(double metres) {
  return number(100.0 * metres, 1);
}

// A number, string, boolean or short numeric array as text; "{...}" for anything deeper.
QString valueText(const QJsonValue& v) {
  if (v.isDouble()) {
    return QString::number(v.toDouble(), 'g', 6);
  }
  if (v.isString()) {
    return v.toString();
  }
  if (v.isBool()) {
    return v.toBool() ? ReportText::tr("yes") : ReportText::tr("no");
  }
  if (v.isArray()) {
    QStringList items;
    const QJsonArray a = v.toArray();
    for (int i = 0; i < a.size() && i < kMaxArrayItems; ++i) {
      items << (a[i].isDouble() ? QString::number(a[i].toDouble(), 'g', 4) : QString("..."));
    }
    return "[" + items.join(", ") + (a.size() > kMaxArrayItems ? ", ...]" : "]");
  }
  return "{...}";
}

// "k v, k v" of an object's members (nested objects as "{...}").
QString membersText(const QJsonObject& o) {
  QStringList parts;
  for (auto it = o.begin(); it != o.end(); ++it) {
    parts << it.key() + " " + valueText(it.value());
  }
  return parts.join(", ");
}

// The values of a calibration result, one line each: top-level values as "key = value", an object as
// "key: k v, ..." and an object of objects (e.g. the stimulation ranges per muscle) as one line per
// member, "key.member: k v, ...".
QStringList calibrationValues(const QJsonObject& result) {
  QStringList out;
  for (auto it = result.begin(); it != result.end() && out.size() < kMaxCalibrationValues; ++it) {
    if (!it.value().isObject()) {
      out << it.key() + " = " + valueText(it.value());
      continue;
    }
    const QJsonObject o = it.value().toObject();
    const bool ofObjects =
        !o.isEmpty() && std::all_of(o.begin(), o.end(), [](const QJsonValue& v) { return v.isObject(); });
    if (!ofObjects) {
      out << it.key() + ": " + membersText(o);
      continue;
    }
    for (auto m = o.begin(); m != o.end() && out.size() < kMaxCalibrationValues; ++m) {
      out << it.key() + "." + m.key() + ": " + membersText(m.value().toObject());
    }
  }
  return out;
}

QString degrees(double rad) {
  return number(rad * 180.0 / std::numbers::pi, 1);
}

QString poseText(const JointArray& pose) {
  QStringList joints;
  for (Joint j : kAllJoints) {
    joints << QString::fromUtf8(name(j).data()) + " " + degrees(pose[index(j)]);
  }
  return joints.join(", ");
}

// What a therapist reads of a set-up: segment lengths and calibration RMS in cm, the shoulder model's
// dead time and fit, each muscle's range in uC, the taught poses in deg. The matrices stay in the
// appendix (and in calibration.json).
QStringList setupSummary(const bedside::SetupResult& setup) {
  const ArmGeometry& arm = setup.kinematics.params.arm;
  const int delay = setup.shoulder.fit.model.delay;
  QStringList out;
  out << ReportText::tr("Arm: upper arm %1 cm, forearm %2 cm, forearm link rotation %3 deg")
             .arg(cm(arm.l_u), cm(arm.l_f), degrees(arm.phi_f))
      << ReportText::tr("Kinematic calibration: RMS %1 cm over the poses")
             .arg(number(100.0 * setup.kinematics.rms_m, 2))
      << ReportText::tr("Shoulder model: dead time %1 samples (%2 ms), fit %3 %")
             .arg(delay)
             .arg(delay * 40)
             .arg(number(setup.shoulder.fit.fit_percent, 1));
  for (Muscle m : kAllMuscles) {
    const MuscleCalibration& c = muscle(setup.stimulation, m);
    out << ReportText::tr("%1: threshold %2 uC, maximum %3 uC")
               .arg(QString::fromUtf8(name(m).data()), number(c.threshold_uC, 2), number(c.max_uC, 2));
  }
  out << ReportText::tr("Rest pose (deg): %1").arg(poseText(setup.rest))
      << ReportText::tr("Mouth pose (deg): %1").arg(poseText(setup.mouth));
  if (setup.duration_s > 0.0) {
    out << ReportText::tr("Set-up time: %1 s").arg(number(setup.duration_s, 0));
  }
  return out;
}

QString calibrationTitle(const storage::Calibration& c) {
  return ReportText::tr("%1 (format %2, %3, %4)")
      .arg(c.kind)
      .arg(c.format_version)
      .arg(c.good ? ReportText::tr("accepted") : ReportText::tr("rejected"))
      .arg(c.created_at.toUTC().toString("yyyy-MM-dd HH:mm 'UTC'"));
}

}  // namespace

std::vector<ReportPlot> trialPlots(const trials::TrialRecord& record) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const std::size_t n = record.samples.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPlotPoints - 1) / kMaxPlotPoints);
  ReportPlot angles{
      ReportText::tr("Joint angles"), ReportText::tr("time s"), ReportText::tr("angle deg"), {}, false};
  for (Joint j : kAllJoints) {
    angles.series.push_back({QString::fromUtf8(name(j).data()), {}});
  }
  ReportPlot charges{
      ReportText::tr("Pulse charges"), ReportText::tr("time s"), ReportText::tr("charge uC"), {}, false};
  for (Muscle m : kAllMuscles) {
    charges.series.push_back({QString::fromUtf8(name(m).data()), {}});
  }
  for (std::size_t i = 0; i < n; i += stride) {
    const TelemetryRecord& s = record.samples[i];
    for (std::size_t j = 0; j < kJointCount; ++j) {
      angles.series[j].points.emplace_back(s.time_s, s.angles[j] * kDeg);
    }
    for (std::size_t m = 0; m < kMuscleCount; ++m) {
      charges.series[m].points.emplace_back(s.time_s, s.charge_uC[m]);
    }
  }
  if (n == 0) {
    return {};
  }
  return {angles, charges};
}

QString sessionReportTitle(const SessionReport& report) {
  return ReportText::tr("ReachStim session %1, patient %2")
      .arg(report.session.date.toString(Qt::ISODate), report.patient.code);
}

std::vector<ReportSection> sessionReportSections(const SessionReport& report) {
  std::vector<ReportSection> sections;

  ReportSection session;
  session.heading = ReportText::tr("Patient and session");
  session.lines << ReportText::tr("Patient: %1").arg(report.patient.code)
                << ReportText::tr("Session: %1 on %2")
                       .arg(report.session.id)
                       .arg(report.session.date.toString(Qt::ISODate))
                << ReportText::tr("Therapist: %1").arg(report.session.therapist)
                << ReportText::tr("Exoskeleton: %1").arg(report.session.exoskeleton_notes)
                << ReportText::tr("Electrodes: %1").arg(report.session.electrode_notes);
  if (!report.patient.notes.isEmpty()) {
    session.lines << ReportText::tr("Notes: %1").arg(report.patient.notes);
  }
  sections.push_back(session);

  ReportSection calibration;
  calibration.heading = ReportText::tr("Calibration");
  if (report.calibrations.empty()) {
    calibration.lines << ReportText::tr("No calibration stored with this session.");
  }
  for (const storage::Calibration& c : report.calibrations) {
    calibration.lines << calibrationTitle(c);
    QStringList lines{ReportText::tr("(its values are in the appendix)")};
    if (auto setup = bedside::calibrationFromJson(c.result);
        setup && c.kind == bedside::kStoredCalibrationKind) {
      // calibrationFromJson reads a file to start a new session from (no set-up time of its own); the
      // report wants the time this set-up took.
      bedside::SetupResult read = *setup;
      read.duration_s = c.result.value("setup_duration_s").toDouble();
      lines = setupSummary(read);
    }
    for (const QString& line : lines) {
      calibration.lines << "    " + line;
    }
  }
  sections.push_back(calibration);

  ReportSection trials;
  trials.heading = ReportText::tr("Trials");
  trials.tableHeader =
      QStringList{ReportText::tr("trial"),      ReportText::tr("task"),      ReportText::tr("outcome"),
                  ReportText::tr("duration s"), ReportText::tr("movements"), ReportText::tr("samples"),
                  ReportText::tr("lost")};
  for (const storage::TrialInfo& t : report.trials) {
    trials.tableRows.push_back({QString::number(t.trial_number), t.task, trials::name(t.outcome),
                                number(t.end_s, 1), QString::number(t.movements), QString::number(t.samples),
                                QString::number(t.samples_dropped + t.events_dropped)});
  }
  if (report.trials.empty()) {
    trials.lines << ReportText::tr("No trial recorded in this session.");
  }
  sections.push_back(trials);

  for (std::size_t i = 0; i < report.records.size(); ++i) {
    const trials::TrialRecord& r = report.records[i];
    ReportSection movements;
    movements.heading = ReportText::tr("Trial %1: %2 (%3)")
                            .arg(r.trial)
                            .arg(QString::fromStdString(r.task), trials::name(r.outcome));
    movements.tableHeader = QStringList{ReportText::tr("movement"),     ReportText::tr("duration s"),
                                        ReportText::tr("error exo cm"), ReportText::tr("error tracker cm"),
                                        ReportText::tr("slips"),        ReportText::tr("outcome")};
    for (const trials::MovementResult& m : r.movements) {
      movements.tableRows.push_back({QString::fromStdString(m.name), number(m.active_s, 2),
                                     cm((m.exo_g - m.target_g).norm()),
                                     m.tracker_valid ? cm((m.tracker_g - m.target_g).norm()) : QString("-"),
                                     QString::number(m.slips), trials::name(m.outcome)});
    }
    movements.lines << ReportText::tr("Task success: %1").arg(taskSuccessText(r));
    if (r.movements.empty()) {
      movements.lines << ReportText::tr("No movement finished.");
    }
    movements.plots = trialPlots(r);
    sections.push_back(movements);
  }

  // The raw values of every calibration, for the engineer (a summary above, all of them here).
  if (!report.calibrations.empty()) {
    ReportSection appendix;
    appendix.heading = ReportText::tr("Appendix: calibration values");
    for (const storage::Calibration& c : report.calibrations) {
      appendix.lines << calibrationTitle(c);
      for (const QString& value : calibrationValues(c.result)) {
        appendix.lines << "    " + value;
      }
    }
    sections.push_back(appendix);
  }
  return sections;
}

}  // namespace reachstim::reports
