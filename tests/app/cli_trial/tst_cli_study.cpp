// reachstim-cli study --cohort random and trial --subject random:SEED as other programs use them: the
// folders R01.. with the trial files of S1-S5's folders, tables listing every subject, random:SEED as the
// cohort's R01 and reproducible, S1-S5 unchanged without --cohort, and bad options refused with exit 2.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"

namespace {

using Run = reachstim::testing::CliRun;
using reachstim::testing::runCli;

const QStringList kTrialFiles{"calibration.json",  "events.csv",   "movements.csv", "poses.csv",
                              "step_response.csv", "summary.json", "timeseries.csv"};

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// movements.csv without its subject column (the first), which names the subject differently.
QStringList movementsWithoutSubject(const QString& path) {
  QStringList rows = QString::fromUtf8(bytes(path)).split('\n', Qt::SkipEmptyParts);
  for (QString& row : rows) {
    row = row.mid(row.indexOf(','));
  }
  return rows;
}

}  // namespace

class TstCliStudy : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString cohort_;  // study --cohort random --count 3 --seed 4 --repeat 1

 private slots:
  void initTestCase() {
    dir_.setAutoRemove(qEnvironmentVariableIsEmpty("REACHSTIM_KEEP_TEST_FILES"));
    cohort_ = dir_.filePath("cohort");
    const Run run = runCli(
        {"study", "--cohort", "random", "--count", "3", "--seed", "4", "--repeat", "1", "--out", cohort_},
        240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["subjects"].toArray().size(), 3);
  }

  void writesOneFolderPerSubjectWithTheStudyFiles() {
    const QDir out(cohort_);
    QCOMPARE(out.entryList(QDir::Dirs | QDir::NoDotAndDotDot), (QStringList{"R01", "R02", "R03"}));
    QCOMPARE(out.entryList(QDir::Files), (QStringList{"tables.csv", "tables.md"}));
    for (const QString& subject : {"R01", "R02", "R03"}) {
      QCOMPARE(QDir(out.filePath(subject)).entryList(QDir::Files), kTrialFiles);
      const QJsonObject summary =
          QJsonDocument::fromJson(bytes(out.filePath(subject + "/summary.json"))).object();
      QCOMPARE(summary["subject"].toString(), subject);
      QCOMPARE(summary["trials"].toInt(), 1);
    }
    const QString md = QString::fromUtf8(bytes(out.filePath("tables.md")));
    const QString csv = QString::fromUtf8(bytes(out.filePath("tables.csv")));
    QVERIFY(md.contains("3 simulated subjects"));
    for (const QString& subject : {"R01", "R02", "R03"}) {
      QCOMPARE(md.count("\n| " + subject + " | "), 4);  // Tables 3 and 2, task success, joints at lock
      QVERIFY(csv.contains("\n4," + subject + ",total_s,"));
    }
  }

  void randomSeedIsTheCohortsFirstSubjectAndReproducible() {
    QStringList summaries;
    for (const char* name : {"a", "b"}) {
      const QString out = dir_.filePath(name);
      const Run run = runCli({"trial", "--subject", "random:4", "--seed", "4", "--out", out}, 120000);
      QVERIFY2(run.exitCode == 0, run.err.constData());
      QCOMPARE(run.json()["subject"].toString(), QString("random:4"));
      summaries << QString::fromUtf8(bytes(QDir(out).filePath("summary.json")));
    }
    QCOMPARE(summaries[0], summaries[1]);
    // The same person and noise as R01 of the cohort drawn with seed 4: the same movements.
    QCOMPARE(movementsWithoutSubject(dir_.filePath("a/movements.csv")),
             movementsWithoutSubject(QDir(cohort_).filePath("R01/movements.csv")));
    const Run other =
        runCli({"trial", "--subject", "random:5", "--seed", "4", "--out", dir_.filePath("c")}, 120000);
    QVERIFY2(other.exitCode == 0, other.err.constData());
    QVERIFY(bytes(dir_.filePath("c/calibration.json")) != bytes(dir_.filePath("a/calibration.json")));
  }

  void withoutCohortTheStudyIsS1ToS5() {
    const QString out = dir_.filePath("s1s5");
    const Run run = runCli({"study", "--repeat", "1", "--out", out}, 240000);
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(QDir(out).entryList(QDir::Dirs | QDir::NoDotAndDotDot),
             (QStringList{"S1", "S2", "S3", "S4", "S5"}));
  }

  void refusesBadOptions_data() {
    QTest::addColumn<QStringList>("args");
    const QString out = dir_.filePath("refused");
    QTest::newRow("count 0") << QStringList{"study", "--cohort", "random", "--count", "0", "--out", out};
    QTest::newRow("count 1000") << QStringList{"study", "--cohort", "random", "--count",
                                               "1000",  "--out",    out};
    QTest::newRow("count 2.5") << QStringList{"study", "--cohort", "random", "--count", "2.5", "--out", out};
    QTest::newRow("count word") << QStringList{"study", "--cohort", "random", "--count",
                                               "many",  "--out",    out};
    QTest::newRow("count alone") << QStringList{"study", "--count", "3", "--out", out};
    QTest::newRow("cohort kind") << QStringList{"study", "--cohort", "clinic", "--out", out};
    QTest::newRow("seed -1") << QStringList{"study", "--cohort", "random", "--seed", "-1", "--out", out};
    QTest::newRow("seed 1.5") << QStringList{"study", "--cohort", "random", "--seed", "1.5", "--out", out};
    QTest::newRow("seed huge") << QStringList{"study", "--cohort", "random", "--seed", "1e30", "--out", out};
    QTest::newRow("random:") << QStringList{"trial", "--subject", "random:", "--out", out};
    QTest::newRow("random:-3") << QStringList{"trial", "--subject", "random:-3", "--out", out};
    QTest::newRow("random:x") << QStringList{"trial", "--subject", "random:x", "--out", out};
    QTest::newRow("random:1.5") << QStringList{"trial", "--subject", "random:1.5", "--out", out};
  }

  void refusesBadOptions() {
    QFETCH(QStringList, args);
    const Run run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.out.isEmpty());
    QCOMPARE(run.err.count('\n'), 1);
    QVERIFY(!QFileInfo::exists(dir_.filePath("refused")));
  }
};

QTEST_GUILESS_MAIN(TstCliStudy)
#include "tst_cli_study.moc"
