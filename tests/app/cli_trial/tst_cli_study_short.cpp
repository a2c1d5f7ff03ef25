// A short study end to end, as CI runs it: every preset S1-S5, one drinking trial each, with
// `--controller reachstim` and `--controller paper`. It bounds what the README's "Results on the virtual
// patient" claims (Table 3's errors, the reached share, the task time) by the spread measured over seeds
// 1-6 of this short study (the bounds below say what was measured), shows the two controllers apart, and
// checks that `trial --controller paper` runs the same controller as the study.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

namespace {

using reachstim::testing::CliRun;
using reachstim::testing::readCsv;
using reachstim::testing::runCli;
using reachstim::testing::Table;

const QStringList kPresets{"S1", "S2", "S3", "S4", "S5"};

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A CSV file as rows of named cells (the files have no quoted commas in the columns read here).
struct StudyFigures {
  double all_exo_cm = -1, all_tracker_cm = -1, object_exo_cm = -1, total_s = -1;
  double reached_share = -1;
  double success_fraction = -1;  // tables.csv's task success over every trial
  int movements = 0;
};

StudyFigures readStudy(const QString& dir) {
  StudyFigures f;
  const Table tables = readCsv(QDir(dir).filePath("tables.csv"));
  for (std::size_t r = 0; r < tables.rows.size(); ++r) {
    if (tables.at(r, "table") == "success" && tables.at(r, "subject") == "all" &&
        tables.at(r, "figure") == "task_success_fraction") {
      f.success_fraction = tables.number(r, "ours");
    }
    if (tables.at(r, "subject") != "mean") {
      continue;
    }
    const QString figure = tables.at(r, "figure");
    const double value = tables.number(r, "ours");
    if (figure == "all_exo_cm")
      f.all_exo_cm = value;
    if (figure == "all_tracker_cm")
      f.all_tracker_cm = value;
    if (figure == "object_exo_cm")
      f.object_exo_cm = value;
    if (figure == "total_s")
      f.total_s = value;
  }
  int reached = 0;
  for (const QString& subject : kPresets) {
    const Table movements = readCsv(QDir(dir).filePath(subject + "/movements.csv"));
    for (std::size_t r = 0; r < movements.rows.size(); ++r) {
      ++f.movements;
      reached += movements.at(r, "outcome") == "reached" ? 1 : 0;
    }
  }
  f.reached_share = f.movements > 0 ? static_cast<double>(reached) / f.movements : -1.0;
  return f;
}

QString describe(const char* name, const StudyFigures& f) {
  return QString("%1: all via exo %2 cm, via tracker %3 cm, object via exo %4 cm, task %5 s, reached %6")
      .arg(name)
      .arg(f.all_exo_cm, 0, 'f', 2)
      .arg(f.all_tracker_cm, 0, 'f', 2)
      .arg(f.object_exo_cm, 0, 'f', 2)
      .arg(f.total_s, 0, 'f', 1)
      .arg(f.reached_share, 0, 'f', 2);
}

// "lo <= value <= hi", with the figure named when it fails.
#define VERIFY_WITHIN(value, lo, hi, what)     \
  QVERIFY2((value) >= (lo) && (value) <= (hi), \
           qPrintable(QString("%1 = %2, outside [%3, %4]").arg(what).arg(value).arg(lo).arg(hi)))

}  // namespace

class TstCliStudyShort : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  StudyFigures ours_, paper_;

  // Ours as the README's figures were measured: with the tracker's final correction
  // (tst_cli_tracker_correction checks what it changes).
  CliRun study(const QString& controller) {
    return runCli({"study", "--repeat", "1", "--seed", "1", "--controller", controller, "--out",
                   dir_.filePath(controller)},
                  120000);
  }

 private slots:
  void initTestCase() {
    dir_.setAutoRemove(qEnvironmentVariableIsEmpty("REACHSTIM_KEEP_TEST_FILES"));
    for (const char* controller : {"reachstim", "paper"}) {
      const CliRun run = study(controller);
      QVERIFY2(run.exitCode == 0, run.err.constData());
    }
    ours_ = readStudy(dir_.filePath("reachstim"));
    paper_ = readStudy(dir_.filePath("paper"));
    qInfo("%s", qPrintable(describe("reachstim", ours_)));
    qInfo("%s", qPrintable(describe("paper", paper_)));
    QCOMPARE(ours_.movements, 40);  // 5 subjects x 8 movements: every trial ran to its end
    QCOMPARE(paper_.movements, 40);
  }

  // README (5 trials, learning on): 0.2 cm via exoskeleton, 0.9 cm via tracker, object 0.6 cm, 45.1 s, 200 /
  // 200 reached, 25 / 25 trials succeeded. One trial per subject cannot learn: seeds 1-6 of this short study
  // measured 0.24-0.31 / 0.87-0.97 / 0.49-0.81 cm, 50.6-52.9 s, 1.0, 5 of 5 succeeded (with the 12 poses
  // recorded resting in the shells, the elbow's slip catch and whole-charge ramp, the shoulder relaxing to
  // zero; before them, without the tracker correction, 0.4 / 2.7-2.9 / 0.8-0.9 cm, 56.5-62.1 s, 0.95-0.98).
  void oursStaysWhereTheReadmeSays() {
    VERIFY_WITHIN(ours_.all_exo_cm, 0.1, 0.6, "all positions via exoskeleton [cm]");
    VERIFY_WITHIN(ours_.all_tracker_cm, 0.6, 1.5, "all positions via tracker [cm]");
    VERIFY_WITHIN(ours_.object_exo_cm, 0.3, 1.2, "object via exoskeleton [cm]");
    VERIFY_WITHIN(ours_.total_s, 45.0, 60.0, "total task time [s]");
    VERIFY_WITHIN(ours_.reached_share, 0.9, 1.0, "share of movements reached");
    VERIFY_WITHIN(ours_.success_fraction, 0.6, 1.0, "task success");
    VERIFY_WITHIN(paper_.success_fraction, 0.0, 0.2, "task success of the paper's controller");
  }

  // README: 0.7 cm via exoskeleton, 2.6 cm via tracker, object 1.0 cm, 61.2 s, 53 / 200 reached.
  // Seeds 1-6 measured 0.76-1.16 / 2.48-2.80 / 0.85-1.27 cm, 58.5-61.9 s, 0.175-0.375.
  void paperControllerStaysWhereTheReadmeSays() {
    VERIFY_WITHIN(paper_.all_exo_cm, 0.6, 1.4, "all positions via exoskeleton [cm]");
    VERIFY_WITHIN(paper_.all_tracker_cm, 2.2, 3.7, "all positions via tracker [cm]");
    VERIFY_WITHIN(paper_.object_exo_cm, 0.5, 2.5, "object via exoskeleton [cm]");
    VERIFY_WITHIN(paper_.total_s, 54.0, 72.0, "total task time [s]");
    VERIFY_WITHIN(paper_.reached_share, 0.15, 0.45, "share of movements reached");
  }

  // The harder patient: the tracker sees the arm inside the shells and the camera's own error, so with the
  // paper's hand-held calibration poses it is centimetres worse than the exoskeleton, as in the paper (2.3
  // cm; measured 1.45-1.81 cm over seeds 1-6). Ours records the poses with the arm resting in its shells,
  // so the fit takes the sag in: 0.56-0.72 cm over the same seeds.
  void trackerIsWorseThanTheExoskeletonAsInThePaper() {
    const double paperGap = paper_.all_tracker_cm - paper_.all_exo_cm;
    const double oursGap = ours_.all_tracker_cm - ours_.all_exo_cm;
    QVERIFY2(paperGap >= 1.2, qPrintable(describe("paper", paper_)));
    QVERIFY2(oursGap <= paperGap - 0.5,
             qPrintable(describe("reachstim", ours_) + "; " + describe("paper", paper_)));
  }

  // The two controllers differ where the README says: ours reaches more movements and places the arm
  // more accurately (every seed 1-6: reached 0.95-0.98 vs 0.25-0.33, via exoskeleton 0.4 vs
  // 0.78-1.09 cm); the paper's has no slip correction and no speed bound.
  void theControllersDiffer() {
    QVERIFY(ours_.reached_share > paper_.reached_share + 0.1);
    QVERIFY(ours_.all_exo_cm < paper_.all_exo_cm);
    const QString md = QString::fromUtf8(bytes(dir_.filePath("paper/tables.md")));
    QVERIFY(md.contains("Controller: paper (the paper's printed constants). Slip correction: off."));
    QVERIFY(QString::fromUtf8(bytes(dir_.filePath("reachstim/tables.md")))
                .contains("Controller: reachstim. Slip correction: on."));
    for (const QString& subject : kPresets) {
      const Table movements = readCsv(dir_.filePath("paper/" + subject + "/movements.csv"));
      QVERIFY(!movements.rows.empty());
      for (std::size_t r = 0; r < movements.rows.size(); ++r) {
        QCOMPARE(movements.at(r, "corrections"), QString("0"));
      }
    }
  }

  // trial --controller paper is the study's paper controller: S1's trial is the same, movement by movement.
  void trialRunsTheSameController() {
    const QString out = dir_.filePath("trial");
    const CliRun run =
        runCli({"trial", "--subject", "S1", "--seed", "1", "--controller", "paper", "--out", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(bytes(QDir(out).filePath("movements.csv")), bytes(dir_.filePath("paper/S1/movements.csv")));
  }

  void refusesAnUnknownController_data() {
    QTest::addColumn<QString>("command");
    QTest::newRow("study") << "study";
    QTest::newRow("trial") << "trial";
  }
  void refusesAnUnknownController() {
    QFETCH(QString, command);
    const CliRun run = runCli({command, "--controller", "mundus", "--out", dir_.filePath("refused")});
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.out.isEmpty());
    QVERIFY2(run.err.contains("--controller must be 'paper' or 'reachstim', not 'mundus'"),
             run.err.constData());
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY(!QDir(dir_.filePath("refused")).exists());
  }

  void refusesUnknownCalibrationPoses_data() { refusesAnUnknownController_data(); }
  void refusesUnknownCalibrationPoses() {
    QFETCH(QString, command);
    const CliRun run =
        runCli({command, "--calibration-poses", "floating", "--out", dir_.filePath("refused")});
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.contains("--calibration-poses must be 'resting' or 'held', not 'floating'"),
             run.err.constData());
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY(!QDir(dir_.filePath("refused")).exists());
  }

  // The paper's controller records the 12 poses held by the hands, ours resting in the shells; tables.md says
  // which.
  void theCalibrationPosesAreOnRecord() {
    QVERIFY(QString::fromUtf8(bytes(dir_.filePath("paper/tables.md")))
                .contains("Calibration poses: held by the hands."));
    QVERIFY(QString::fromUtf8(bytes(dir_.filePath("reachstim/tables.md")))
                .contains("Calibration poses: resting in the shells."));
  }
};

QTEST_GUILESS_MAIN(TstCliStudyShort)
#include "tst_cli_study_short.moc"
