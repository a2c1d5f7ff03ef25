#include "app/reports/progress_report.h"

#include "app/reports/csv_writer.h"
#include "app/reports/report_text.h"

#include <cmath>

namespace reachstim::reports {

namespace {

constexpr double kCmPerM = 100.0;
constexpr double kPercent = 100.0;
constexpr double kProgressPlotMm = 45.0;  // the three plots fit on the first page with the table

QString shown(double value, int decimals) {
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QString("-");
}

}  // namespace

QStringList progressCsvHeader() {
  return {"session_id",
          "date",
          "trials",
          "completed",
          "movements",
          "exo_error_cm",
          "tracker_error_cm",
          "task_time_s",
          "mean_charge_uC",
          "stimulation_level_percent",
          "charge_per_movement_uCs"};
}

QStringList progressCsvRow(const SessionProgress& r) {
  return {QString::number(r.session_id),
          r.date.toString(Qt::ISODate),
          QString::number(r.trials),
          QString::number(r.completed),
          QString::number(r.movements),
          CsvWriter::number(kCmPerM * r.exo_error_m, 3),
          CsvWriter::number(kCmPerM * r.tracker_error_m, 3),
          CsvWriter::number(r.task_time_s, 3),
          CsvWriter::number(r.mean_charge_uC, 4),
          CsvWriter::number(kPercent * r.stimulation_level, 3),
          CsvWriter::number(r.charge_per_movement_uCs, 4)};
}

storage::Status writeProgressCsv(const QString& path, const std::vector<SessionProgress>& rows) {
  CsvWriter csv(path);
  csv.writeRow(progressCsvHeader());
  for (const SessionProgress& r : rows) {
    csv.writeRow(progressCsvRow(r));
  }
  if (!csv.finish()) {
    return Error{csv.error().toStdString()};
  }
  return storage::Done{};
}

QString progressReportTitle(const QString& patientCode) {
  return ReportText::tr("ReachStim progress, patient %1").arg(patientCode);
}

std::vector<ReportSection> progressReportSections(const QString& patientCode,
                                                  const std::vector<SessionProgress>& rows) {
  ReportSection summary;
  summary.heading = ReportText::tr("Patient");
  summary.lines << ReportText::tr("Patient: %1").arg(patientCode);
  if (rows.empty()) {
    summary.lines << ReportText::tr("No session stored for this patient.");
  } else {
    summary.lines << ReportText::tr("Sessions: %1, from %2 to %3")
                         .arg(rows.size())
                         .arg(rows.front().date.toString(Qt::ISODate),
                              rows.back().date.toString(Qt::ISODate));
  }
  summary.lines
      << ReportText::tr("Figures over the completed trials of each session.")
      << ReportText::tr(
             "Positioning error: mean distance between reached and target hand position, "
             "per movement.")
      << ReportText::tr("Task time: summed active controller time of a trial, mean over trials.")
      << ReportText::tr("Stimulation level: mean pulse charge during the movements, in percent of the")
      << ReportText::tr("    muscle's calibrated range (0 = motor threshold, 100 = tolerance limit).")
      << ReportText::tr(
             "Dose: pulse charge times 0.04 s, summed over the muscles and samples of a "
             "movement.");

  ReportSection table;
  table.heading = ReportText::tr("Sessions");
  table.tableHeader =
      QStringList{ReportText::tr("date"),      ReportText::tr("trials"),     ReportText::tr("done"),
                  ReportText::tr("exo cm"),    ReportText::tr("tracker cm"), ReportText::tr("time s"),
                  ReportText::tr("charge uC"), ReportText::tr("level %"),    ReportText::tr("dose uC*s")};
  for (const SessionProgress& r : rows) {
    table.tableRows.push_back({r.date.toString(Qt::ISODate), QString::number(r.trials),
                               QString::number(r.completed), shown(kCmPerM * r.exo_error_m, 1),
                               shown(kCmPerM * r.tracker_error_m, 1), shown(r.task_time_s, 1),
                               shown(r.mean_charge_uC, 2), shown(kPercent * r.stimulation_level, 1),
                               shown(r.charge_per_movement_uCs, 1)});
  }

  ReportSection plots;
  plots.heading = ReportText::tr("Progress over sessions");
  const QDate first = rows.empty() ? QDate() : rows.front().date;
  const QString days = ReportText::tr("days since %1").arg(first.toString(Qt::ISODate));
  ReportPlot error{ReportText::tr("Positioning error"), days, ReportText::tr("error cm"), {}, true};
  error.series = {{ReportText::tr("via exoskeleton"), {}}, {ReportText::tr("via tracker"), {}}};
  ReportPlot time{ReportText::tr("Task time"), days, ReportText::tr("time s"), {}, true};
  time.series = {{ReportText::tr("active time per trial"), {}}};
  ReportPlot stimulation{
      ReportText::tr("Stimulation needed"), days, ReportText::tr("level % of range"), {}, true};
  stimulation.series = {{ReportText::tr("mean charge in the calibrated range"), {}}};
  for (const SessionProgress& r : rows) {
    const double x = static_cast<double>(first.daysTo(r.date));
    error.series[0].points.emplace_back(x, kCmPerM * r.exo_error_m);
    error.series[1].points.emplace_back(x, kCmPerM * r.tracker_error_m);
    time.series[0].points.emplace_back(x, r.task_time_s);
    stimulation.series[0].points.emplace_back(x, kPercent * r.stimulation_level);
  }
  for (ReportPlot* plot : {&error, &time, &stimulation}) {
    plot->height_mm = kProgressPlotMm;
  }
  plots.plots = {error, time, stimulation};
  return {summary, table, plots};
}

}  // namespace reachstim::reports
