// The study's cohort loop (app/cli/study_runner.h) with a subject who cannot be set up: a medial deltoid
// that does not respond below the set-up's 40 uC search limit (a denervated muscle). That subject keeps
// its folder and its rows in tables.md and tables.csv, saying why; the other subject is measured and the
// means are its figures alone.
#include "app/cli/study_runner.h"
#include "app/task_files/task_library.h"
#include "devices/sim/subject.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using namespace reachstim;

QString text(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly | QIODevice::Text) ? QString::fromUtf8(f.readAll()) : QString();
}

// The Table 3 line of `subject` in tables.md, without the subject's own cell.
QString table3Cells(const QString& md, const QString& row) {
  const qsizetype at = md.indexOf("\n| " + row + " |");
  if (at < 0) {
    return {};
  }
  const qsizetype cells = at + 5 + row.size();  // after "\n| <row> |"
  return md.mid(cells, md.indexOf('\n', cells) - cells);
}

}  // namespace

class TstStudyRunner : public QObject {
  Q_OBJECT

 private slots:
  void aSubjectWhoCannotBeSetUpIsReportedNotDropped() {
    QTemporaryDir dir;
    sim::SubjectParams measured = sim::randomCohort(4, 2)[0];
    sim::SubjectParams nonResponder = sim::randomCohort(4, 2)[1];
    auto& deltoid = nonResponder.muscles[index(Muscle::DeltoidMedial)];
    deltoid.recruitment_threshold_uC = 50.0;
    deltoid.recruitment_saturation_uC = 60.0;
    sim::finalizeSubject(nonResponder);
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY(task);
    cli::TrialRunOptions options;
    options.seed = 4;

    auto study = cli::runStudy({nonResponder, measured}, *task, options, dir.path());
    QVERIFY2(study, study ? "" : study.error().c_str());
    QCOMPARE(study->failed, 1);
    QCOMPARE(study->subjects.size(), 2);
    const QString why = study->subjects[0].toObject()["error"].toString();
    QVERIFY2(why.contains("medial-deltoid"), qPrintable(why));
    QCOMPARE(study->subjects[0].toObject()["subject"].toString(), QString("R02"));
    QCOMPARE(study->subjects[1].toObject()["trials"].toInt(), 1);

    QCOMPARE(QDir(dir.filePath("R02")).entryList(QDir::Files), QStringList{"summary.json"});
    QCOMPARE(QDir(dir.filePath("R01")).entryList(QDir::Files).size(), 7);

    const QString md = text(dir.filePath("tables.md"));
    QVERIFY(md.contains("2 simulated subjects"));
    QVERIFY(md.contains("1 of them could not be run"));
    QVERIFY2(table3Cells(md, "R02").startsWith(" not run: " + why), qPrintable(md));
    QVERIFY(md.contains("| R02 | not run | - | - | -"));        // Table 2
    QVERIFY(md.contains("| R02 | not run | - | - |\n"));        // task success
    QVERIFY(md.contains("| R02 | - | - | - | - | - | - |\n"));  // joints at lock
    // The mean row is the measured subject's alone.
    const QString r01 = table3Cells(md, "R01");
    QVERIFY(!r01.isEmpty() && r01.contains('.'));
    QCOMPARE(QString(table3Cells(md, "**mean ours**")).remove("**"), r01);

    const QString csv = text(dir.filePath("tables.csv"));
    const QString quoted = why.contains(',') ? '"' + QString(why).replace('"', "\"\"") + '"' : why;
    QVERIFY2(csv.contains("\nfailed,R02," + quoted + ",,\n"), qPrintable(csv.left(400)));
    QVERIFY(csv.contains("R01") && csv.contains("total_s"));
    QVERIFY(!csv.contains("success,R02,") && csv.contains("\nsuccess,all,trials,1,\n"));
  }
};

QTEST_GUILESS_MAIN(TstStudyRunner)
#include "tst_study_runner.moc"
