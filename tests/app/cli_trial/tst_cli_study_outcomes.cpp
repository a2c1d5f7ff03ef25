// What `reachstim-cli study` reports beyond the paper (issue 14), recomputed from the files it wrote: the
// six speed-at-lock / slide-after-lock columns of movements.csv from timeseries.csv's angles and brakes,
// their medians and p95 in tables.csv and tables.md from movements.csv, and the task success (completed,
// every movement within 3 cm via the tracker) in summary.json, tables.csv and the answer on stdout from
// movements.csv and the trial outcomes. The old movements.csv columns keep their names and order.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>
#include <numbers>

#include "engine/trials/lock_metrics.h"
#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

namespace {

using reachstim::testing::readCsv;
using reachstim::testing::runCli;
using reachstim::testing::Table;

const char* const kJoints[] = {"theta_u", "phi_u", "theta_f"};
constexpr const char* kOldHeader =
    "subject,trial,movement,start_s,end_s,duration_s,target_x,target_y,target_z,exo_x,exo_y,exo_z,"
    "tracker_x,tracker_y,tracker_z,slips,error_exo_m,error_tracker_m,outcome,corrections";

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct Lock {
  bool locked = false;
  double speed_deg_s = 0, slide_deg = 0;
};

// The definition of docs' lock figures, written again from the CSV columns: the first locked sample after
// a released one inside [start, end], its backward difference, the largest excursion until end or release.
Lock lockFromTimeseries(const Table& ts, int trial, const char* joint, double start_s, double end_s) {
  const QString brake = QString("brake_") + joint;
  std::vector<std::size_t> rows;  // this trial's rows
  for (std::size_t r = 0; r < ts.rows.size(); ++r) {
    if (ts.at(r, "trial").toInt() == trial) {
      rows.push_back(r);
    }
  }
  const auto inside = [&](std::size_t r) {
    const double t = ts.number(r, "time_s");
    return t >= start_s - 1e-4 && t <= end_s + 1e-4;
  };
  const auto locked = [&](std::size_t r) { return ts.at(r, qPrintable(brake)) == "1"; };
  Lock lock;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (!inside(rows[i]) || !locked(rows[i]) || locked(rows[i - 1])) {
      continue;
    }
    const double deg = 180.0 / std::numbers::pi;
    const double a = ts.number(rows[i], joint);
    lock.locked = true;
    lock.speed_deg_s = std::abs(a - ts.number(rows[i - 1], joint)) * deg /
                       (ts.number(rows[i], "time_s") - ts.number(rows[i - 1], "time_s"));
    for (std::size_t k = i; k < rows.size() && inside(rows[k]) && locked(rows[k]); ++k) {
      lock.slide_deg = std::max(lock.slide_deg, std::abs(ts.number(rows[k], joint) - a) * deg);
    }
    break;
  }
  return lock;
}

// tables.csv's `ours` by (table, subject, figure).
std::map<QString, double> tableFigures(const Table& t) {
  std::map<QString, double> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    out[t.at(r, "table") + "," + t.at(r, "subject") + "," + t.at(r, "figure")] = t.number(r, "ours");
  }
  return out;
}

}  // namespace

class TstCliStudyOutcomes : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString out_;
  QJsonObject answer_;
  QStringList subjects_;  // those that ran (a subject that could not be set up has only summary.json)

 private slots:
  void initTestCase() {
    out_ = dir_.filePath("study");
    const auto run =
        runCli({"study", "--cohort", "random", "--count", "2", "--repeat", "2", "--seed", "3", "--out", out_},
               120000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    answer_ = run.json();
    for (const QString& subject : QDir(out_).entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
      if (QFile::exists(out_ + "/" + subject + "/movements.csv")) {
        subjects_ << subject;
      }
    }
    QVERIFY2(!subjects_.isEmpty(), run.err.constData());
  }

  void lockColumnsAreTheTimeseriesRecomputed() {
    int locks = 0;
    for (const QString& subject : subjects_) {
      const QString movementsText = QString::fromUtf8(bytes(out_ + "/" + subject + "/movements.csv"));
      QVERIFY2(movementsText.startsWith(QString(kOldHeader) + ",speed_at_lock_theta_u_deg_s,"),
               qPrintable(movementsText.left(300)));
      const Table movements = readCsv(out_ + "/" + subject + "/movements.csv");
      const Table ts = readCsv(out_ + "/" + subject + "/timeseries.csv");
      QVERIFY(!movements.rows.empty() && !ts.rows.empty());
      for (std::size_t r = 0; r < movements.rows.size(); ++r) {
        for (const char* joint : kJoints) {
          const Lock expected =
              lockFromTimeseries(ts, movements.at(r, "trial").toInt(), joint, movements.number(r, "start_s"),
                                 movements.number(r, "end_s"));
          const QString speed = movements.at(r, qPrintable(QString("speed_at_lock_%1_deg_s").arg(joint)));
          const QString slide = movements.at(r, qPrintable(QString("slide_after_lock_%1_deg").arg(joint)));
          const QString where = QString("%1 row %2 %3: %4 / %5, expected %6 %7 / %8")
                                    .arg(subject)
                                    .arg(r)
                                    .arg(joint, speed, slide)
                                    .arg(expected.locked)
                                    .arg(expected.speed_deg_s)
                                    .arg(expected.slide_deg);
          QVERIFY2(speed.isEmpty() == !expected.locked && slide.isEmpty() == !expected.locked,
                   qPrintable(where));
          if (expected.locked) {
            ++locks;
            QVERIFY2(std::abs(speed.toDouble() - expected.speed_deg_s) < 0.01, qPrintable(where));
            QVERIFY2(std::abs(slide.toDouble() - expected.slide_deg) < 0.01, qPrintable(where));
          }
        }
      }
    }
    QVERIFY2(locks >= 20, qPrintable(QString::number(locks)));  // the drinking task locks every joint often
  }

  void lockTablesAreTheMovementsSummarised() {
    const auto figures = tableFigures(readCsv(out_ + "/tables.csv"));
    const QString md = QString::fromUtf8(bytes(out_ + "/tables.md"));
    QVERIFY(md.contains("## Joints at the brake lock"));
    std::map<QString, std::vector<double>> pooled;
    const QStringList rows = QStringList(subjects_) << "all";  // named: the range would dangle
    for (const QString& who : rows) {
      std::map<QString, std::vector<double>> values;  // column -> this subject's values
      if (who == "all") {
        values = pooled;
      } else {
        const Table movements = readCsv(out_ + "/" + who + "/movements.csv");
        for (std::size_t r = 0; r < movements.rows.size(); ++r) {
          for (const char* joint : kJoints) {
            for (const QString& column : {QString("speed_at_lock_%1_deg_s").arg(joint),
                                          QString("slide_after_lock_%1_deg").arg(joint)}) {
              const QString cell = movements.at(r, qPrintable(column));
              if (!cell.isEmpty()) {
                values[column].push_back(cell.toDouble());
                pooled[column].push_back(cell.toDouble());
              }
            }
          }
        }
      }
      // tables.md's row: "median / p95" per joint, speed then slide, to one decimal.
      const QRegularExpression rowPattern("\\n\\| (\\*\\*)?" + who +
                                          "(\\*\\*)? \\| ([0-9.]+ / [0-9.]+ \\| ){5}");
      const auto row = rowPattern.match(md);
      QVERIFY2(row.hasMatch(), qPrintable(who));
      const QStringList cells = md.mid(row.capturedStart() + 1).section('\n', 0, 0).split('|').mid(2, 6);
      QCOMPARE(cells.size(), 6);
      int cell = 0;
      for (const char* joint : kJoints) {
        const QString key = QString("lock,%1,%2").arg(who, joint);
        const auto& speeds = values[QString("speed_at_lock_%1_deg_s").arg(joint)];
        const auto& slides = values[QString("slide_after_lock_%1_deg").arg(joint)];
        QVERIFY2(figures.count(key + "_locks") == 1, qPrintable(key));
        QCOMPARE(figures.at(key + "_locks"), static_cast<double>(speeds.size()));
        const std::pair<const char*, double> expected[] = {
            {"_speed_at_lock_median_deg_s", reachstim::trials::quantile(speeds, 0.5)},
            {"_speed_at_lock_p95_deg_s", reachstim::trials::quantile(speeds, 0.95)},
            {"_slide_after_lock_median_deg", reachstim::trials::quantile(slides, 0.5)},
            {"_slide_after_lock_p95_deg", reachstim::trials::quantile(slides, 0.95)}};
        for (int i = 0; i < 4; ++i) {
          const double written = figures.at(key + expected[i].first);
          QVERIFY2(std::abs(written - expected[i].second) < 0.002, qPrintable(QString("%1%2: %3 vs %4")
                                                                                  .arg(key, expected[i].first)
                                                                                  .arg(written)
                                                                                  .arg(expected[i].second)));
          const double shown = cells[cell + i / 2].split('/')[i % 2].trimmed().toDouble();
          QVERIFY2(std::abs(shown - expected[i].second) < 0.051, qPrintable(key + " in tables.md"));
        }
        cell += 2;
      }
    }
  }

  void taskSuccessIsTheTrackerRuleOnTheFiles() {
    const auto figures = tableFigures(readCsv(out_ + "/tables.csv"));
    int trials = 0, succeeded = 0;
    for (const QString& subject : subjects_) {
      const QJsonObject summary =
          QJsonDocument::fromJson(bytes(out_ + "/" + subject + "/summary.json")).object();
      const QJsonArray outcomes = summary["outcomes"].toArray();
      const Table movements = readCsv(out_ + "/" + subject + "/movements.csv");
      std::vector<bool> success;
      for (const auto& o : outcomes) {
        success.push_back(o.toString() == "completed");
      }
      for (std::size_t r = 0; r < movements.rows.size(); ++r) {
        const QString error = movements.at(r, "error_tracker_m");  // empty: no valid tracker reading
        const auto t = static_cast<std::size_t>(movements.at(r, "trial").toInt() - 1);
        if (error.isEmpty() || error.toDouble() > 0.03) {
          success[t] = false;
        }
      }
      const QJsonArray verdicts = summary["task_success_trials"].toArray();
      QCOMPARE(static_cast<std::size_t>(verdicts.size()), success.size());
      bool all = true;
      int mine = 0;
      for (std::size_t t = 0; t < success.size(); ++t) {
        QCOMPARE(verdicts[static_cast<int>(t)].toObject()["task_success"].toBool(),
                 static_cast<bool>(success[t]));
        QCOMPARE(verdicts[static_cast<int>(t)].toObject()["failure"].toString() == "none",
                 static_cast<bool>(success[t]));
        all = all && success[t];
        mine += success[t] ? 1 : 0;
      }
      QCOMPARE(summary["task_success"].toBool(), all);
      QVERIFY(std::abs(summary["task_success_fraction"].toDouble() - double(mine) / success.size()) < 1e-12);
      QVERIFY(figures.count("success," + subject + ",trials_succeeded") == 1);
      QCOMPARE(figures.at("success," + subject + ",trials_succeeded"), static_cast<double>(mine));
      trials += static_cast<int>(success.size());
      succeeded += mine;
    }
    QVERIFY(figures.count("success,all,trials") == 1 &&
            figures.count("success,all,task_success_fraction") == 1);
    QCOMPARE(figures.at("success,all,trials"), static_cast<double>(trials));
    QVERIFY(std::abs(figures.at("success,all,task_success_fraction") - double(succeeded) / trials) < 1e-4);
    QVERIFY(std::abs(answer_["task_success_fraction"].toDouble() - double(succeeded) / trials) < 1e-12);
    QVERIFY(QString::fromUtf8(bytes(out_ + "/tables.md"))
                .contains(QString("| **all** | %1 / %2 | **").arg(succeeded).arg(trials)));
  }
};

QTEST_GUILESS_MAIN(TstCliStudyOutcomes)
#include "tst_cli_study_outcomes.moc"
