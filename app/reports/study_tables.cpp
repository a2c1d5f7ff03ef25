#include "app/reports/study_tables.h"

#include "app/reports/csv_writer.h"
#include "app/reports/study_outcome_tables.h"
#include "app/reports/trial_summary.h"

#include <QDir>
#include <QFile>
#include <QTextStream>

#include <algorithm>
#include <array>
#include <cmath>

namespace reachstim::reports {

namespace {

// Klauer et al. 2014, Table 3 [cm]: per subject A-E, columns all exo, all Kinect, mouth exo, mouth Kinect,
// object exo, object Kinect.
constexpr std::array<std::array<double, 6>, 5> kPaperTable3{{{0.4, 1.7, 1.7, 1.7, 2.7, 1.4},
                                                             {1.9, 3.8, 4.9, 3.9, 5.6, 7.8},
                                                             {2.8, 3.8, 1.5, 5.9, 9.9, 9.1},
                                                             {0.8, 4.8, 2.1, 10.4, 6.8, 6.7},
                                                             {1.8, 4.9, 2.8, 6.7, 12.9, 9.0}}};
constexpr std::array<double, 6> kPaperTable3Mean{1.5, 3.8, 2.6, 5.7, 7.6, 6.8};
// Table 2: RMS of the kinematic calibration [cm], and the all-positions mean error x/y/z via exo [cm].
constexpr std::array<double, 5> kPaperCalibrationRms{0.4, 1.8, 1.4, 1.4, 1.7};
// Table 4 [s]: movements 1-8 per subject A-E, then the total.
constexpr std::array<std::array<double, 5>, 8> kPaperTable4{{{11.2, 7.8, 13.1, 8.4, 9.2},
                                                             {7.5, 6.0, 4.5, 8.5, 6.0},
                                                             {12.2, 11.9, 15.6, 11.7, 16.8},
                                                             {2.3, 12.5, 5.2, 1.7, 10.1},
                                                             {10.1, 9.6, 12.1, 13.0, 10.1},
                                                             {7.9, 3.1, 4.9, 5.5, 3.7},
                                                             {8.2, 12.2, 9.6, 9.4, 10.8},
                                                             {9.1, 9.7, 7.9, 6.6, 11.6}}};
constexpr std::array<double, 5> kPaperTotals{68.3, 72.8, 73.1, 64.8, 78.3};
constexpr double kPaperTotalMean = 71.4;
constexpr const char* kPaperSubjects[] = {"A", "B", "C", "D", "E"};

QString cm(double metres) {
  return QString::number(metres * 100.0, 'f', 1);
}
QString s1(double v) {
  return QString::number(v, 'f', 1);
}

struct Row3 {
  std::array<double, 6> norm{};      // m, Table 3 layout
  std::array<double, 6> distance{};  // m, mean per-movement distance
};

Row3 table3Row(const std::vector<trials::TrialRecord>& trials) {
  const PositionFigures exo = positionFigures(trials, trials::ErrorSource::Exoskeleton);
  const PositionFigures trk = positionFigures(trials, trials::ErrorSource::Tracker);
  const std::array<const trials::ErrorSummary*, 6> cols{&exo.all,   &trk.all,    &exo.mouth,
                                                        &trk.mouth, &exo.object, &trk.object};
  Row3 row;
  for (std::size_t i = 0; i < 6; ++i) {
    row.norm[i] = cols[i]->mean_norm_m;
    row.distance[i] = cols[i]->mean_distance_m;
  }
  return row;
}

}  // namespace

bool writeStudyTables(const QString& dir, const std::vector<SubjectStudy>& subjects, bool slipCorrection,
                      motion::Controller controller, bool trackerCorrection, bool restingPoses,
                      QString* error) {
  std::vector<Row3> rows;
  std::vector<trials::DurationSummary> durations;
  for (const auto& s : subjects) {
    rows.push_back(table3Row(s.trials));
    durations.push_back(trials::summarizeDurations(s.trials));
  }
  const auto failed = static_cast<std::size_t>(std::count_if(
      subjects.begin(), subjects.end(), [](const SubjectStudy& s) { return !s.failure.isEmpty(); }));
  const double n = std::max<double>(1.0, static_cast<double>(subjects.size() - failed));
  Row3 mean;
  double totalMean = 0.0;
  std::size_t firstRun = subjects.size();  // the first subject with trials names the movements
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!subjects[k].failure.isEmpty()) {
      continue;
    }
    firstRun = std::min(firstRun, k);
    for (std::size_t i = 0; i < 6; ++i) {
      mean.norm[i] += rows[k].norm[i] / n;
      mean.distance[i] += rows[k].distance[i] / n;
    }
    totalMean += durations[k].total_mean_s / n;
  }

  QFile md(QDir(dir).filePath("tables.md"));
  if (!md.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    *error = "cannot write " + md.fileName() + ": " + md.errorString();
    return false;
  }
  QTextStream out(&md);
  out << "# ReachStim study on the virtual patient vs. Klauer et al. 2014\n\n"
      << "Controller: " << motion::controllerName(controller)
      << (controller == motion::Controller::Paper ? " (the paper's printed constants)" : "") << ". "
      << "Slip correction: " << (slipCorrection && controller != motion::Controller::Paper ? "on" : "off")
      << ". Tracker correction: "
      << (trackerCorrection && controller != motion::Controller::Paper ? "on" : "off") << ". "
      << "Calibration poses: " << (restingPoses ? "resting in the shells" : "held by the hands") << ". "
      << subjects.size() << " simulated subjects; their rows stand beside the paper's subjects A-E for "
      << "comparison only (they are not the same people).";
  if (failed > 0) {
    out << " " << failed << " of them could not be run (their rows say why); the means are over the other "
        << (subjects.size() - failed) << ".";
  }
  out << "\n\n";

  out << "## Table 3: Euclidean norm of the mean positioning error vector [cm]\n\n"
      << "Per subject: the mean error vector over all trials and positions, then its norm; the last row "
      << "averages over subjects. In brackets: the mean of the per-movement distances, which errors of "
      << "opposite sign cannot hide.\n\n"
      << "| subject | all, exo | all, tracker | mouth, exo | mouth, tracker | object, exo | object, tracker "
         "|\n"
      << "|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out << "| " << subjects[k].subject;
    if (!subjects[k].failure.isEmpty()) {
      out << " | not run: " << QString(subjects[k].failure).replace('|', '/') << " | - | - | - | - | - |\n";
      continue;
    }
    for (std::size_t i = 0; i < 6; ++i) {
      out << " | " << cm(rows[k].norm[i]) << " (" << cm(rows[k].distance[i]) << ")";
    }
    out << " |\n";
  }
  out << "| **mean ours**";
  for (std::size_t i = 0; i < 6; ++i) {
    out << " | **" << cm(mean.norm[i]) << "** (" << cm(mean.distance[i]) << ")";
  }
  out << " |\n";
  for (std::size_t k = 0; k < 5; ++k) {
    out << "| paper " << kPaperSubjects[k];
    for (double v : kPaperTable3[k]) {
      out << " | " << s1(v);
    }
    out << " |\n";
  }
  out << "| **mean paper**";
  for (double v : kPaperTable3Mean) {
    out << " | **" << s1(v) << "**";
  }
  out << " |\n\n";

  out << "## Table 2: kinematic calibration RMS and mean error (SD) over all positions via exoskeleton "
         "[cm]\n\n"
      << "| subject | calibration RMS | x | y | z | paper subject | paper RMS "
         "|\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < subjects.size(); ++k) {
    const auto e = trials::summarizeErrors(subjects[k].trials, trials::ErrorSource::Exoskeleton);
    out << "| " << subjects[k].subject;
    if (!subjects[k].failure.isEmpty()) {
      out << " | not run | - | - | -";
    } else {
      out << " | " << cm(subjects[k].calibration_rms_m);
      for (int i = 0; i < 3; ++i) {
        out << " | " << cm(e.mean[i]) << " (" << cm(e.sd[i]) << ")";
      }
    }
    out << " | " << (k < 5 ? kPaperSubjects[k] : "") << " | " << (k < 5 ? s1(kPaperCalibrationRms[k]) : "")
        << " |\n";
  }

  out << "\n## Table 4: mean durations of the movements [s] (active controller time only)\n\n| movement";
  for (const auto& s : subjects) {
    out << " | " << s.subject;
  }
  out << " | paper A-E | paper mean |\n|---|";
  for (std::size_t k = 0; k < subjects.size(); ++k) {
    out << "---|";
  }
  out << "---|---|\n";
  const std::size_t movementCount = firstRun < durations.size() ? durations[firstRun].movements.size() : 0;
  for (std::size_t m = 0; m < movementCount; ++m) {
    out << "| " << (m + 1) << " " << QString::fromStdString(durations[firstRun].movements[m]);
    for (const auto& d : durations) {
      out << " | " << (m < d.mean_s.size() ? s1(d.mean_s[m]) : QString("-"));
    }
    double paperMean = 0.0;
    QStringList paper;
    for (double v : m < 8 ? kPaperTable4[m] : std::array<double, 5>{}) {
      paper << s1(v);
      paperMean += v / 5.0;
    }
    out << " | " << (m < 8 ? paper.join(" / ") : "-") << " | " << (m < 8 ? s1(paperMean) : "-") << " |\n";
  }
  out << "| **total**";
  for (std::size_t k = 0; k < durations.size(); ++k) {
    out << " | " << (subjects[k].failure.isEmpty() ? "**" + s1(durations[k].total_mean_s) + "**" : "-");
  }
  QStringList paperTotals;
  for (double v : kPaperTotals) {
    paperTotals << s1(v);
  }
  out << " | " << paperTotals.join(" / ") << " | **" << s1(kPaperTotalMean) << "** |\n\n"
      << "Mean total task time, ours: **" << s1(totalMean) << " s** (paper " << s1(kPaperTotalMean) << " s; "
      << s1(kPaperTotalMean - totalMean) << " s below it).\n";
  writeOutcomeTablesMarkdown(out, subjects);
  out.flush();
  md.close();

  CsvWriter csv(QDir(dir).filePath("tables.csv"));
  csv.writeRow({"table", "subject", "figure", "ours", "paper"});
  const char* const figures[] = {"all_exo_cm",       "all_tracker_cm", "mouth_exo_cm",
                                 "mouth_tracker_cm", "object_exo_cm",  "object_tracker_cm"};
  for (std::size_t k = 0; k <= rows.size(); ++k) {
    const bool isMean = k == rows.size();
    if (!isMean && !subjects[k].failure.isEmpty()) {
      csv.writeRow({"failed", subjects[k].subject, subjects[k].failure, "", ""});
      continue;
    }
    const Row3& r = isMean ? mean : rows[k];
    const QString who = isMean ? "mean" : subjects[k].subject;
    for (std::size_t i = 0; i < 6; ++i) {
      const double paper = isMean ? kPaperTable3Mean[i] : (k < 5 ? kPaperTable3[k][i] : std::nan(""));
      csv.writeRow(
          {"3", who, figures[i], CsvWriter::number(r.norm[i] * 100, 2), CsvWriter::number(paper, 1)});
      csv.writeRow({"3", who, QString(figures[i]).replace("_cm", "_mean_distance_cm"),
                    CsvWriter::number(r.distance[i] * 100, 2), ""});
    }
  }
  for (std::size_t k = 0; k < subjects.size(); ++k) {
    if (!subjects[k].failure.isEmpty()) {
      continue;  // its one "failed" row above says why
    }
    csv.writeRow({"2", subjects[k].subject, "calibration_rms_cm",
                  CsvWriter::number(subjects[k].calibration_rms_m * 100, 2),
                  CsvWriter::number(k < 5 ? kPaperCalibrationRms[k] : std::nan(""), 1)});
    for (std::size_t m = 0; m < durations[k].movements.size(); ++m) {
      csv.writeRow({"4", subjects[k].subject,
                    QString("duration_s_%1").arg(QString::fromStdString(durations[k].movements[m])),
                    CsvWriter::number(durations[k].mean_s[m], 2),
                    CsvWriter::number(m < 8 && k < 5 ? kPaperTable4[m][k] : std::nan(""), 1)});
    }
    csv.writeRow({"4", subjects[k].subject, "total_s", CsvWriter::number(durations[k].total_mean_s, 2),
                  CsvWriter::number(k < 5 ? kPaperTotals[k] : std::nan(""), 1)});
  }
  csv.writeRow(
      {"4", "mean", "total_s", CsvWriter::number(totalMean, 2), CsvWriter::number(kPaperTotalMean, 1)});
  writeOutcomeTablesCsv(csv, subjects);
  if (!csv.finish()) {
    *error = csv.error();
    return false;
  }
  return true;
}

}  // namespace reachstim::reports
