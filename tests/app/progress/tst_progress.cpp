// Progress over sessions and the PDF reports. A database with three sessions of one patient (and one of
// another) from synthetic trials whose figures the test works out from the inputs (progress_test_data.h):
// patientProgress() and progress.csv must match them. reachstim-cli report / progress must write PDFs
// that poppler opens: pdfinfo's page count equals the one the writer returned, pdftoppm renders every
// page, the first page is not blank. Bad input (no such session or patient, a corrupt database, an
// output path that cannot be written) gives one line on stderr and exit code 2, and the database is
// never changed.
#include "app/reports/patient_progress.h"
#include "progress_test_data.h"
#include "tests/support/cli_process.h"

#include <QDir>
#include <QImage>
#include <QJsonDocument>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace progress_test;
using namespace reachstim::reports;

namespace {

using Run = reachstim::testing::CliRun;
using reachstim::testing::runProgram;

Run run(const QString& program, const QStringList& args) {
  return runProgram(program, args);
}

Run cli(const QStringList& args) {
  return reachstim::testing::runCli(args);
}

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Fields of a CSV line without quoted commas (ours has none).
QStringList fields(const QByteArray& line) {
  return QString::fromUtf8(line).split(',');
}

void compareNumber(const QString& field, double expected, double tolerance, const char* what) {
  if (std::isnan(expected)) {
    QVERIFY2(field.isEmpty(), qPrintable(QString("%1: '%2' should be empty").arg(what, field)));
    return;
  }
  bool ok = false;
  const double value = field.toDouble(&ok);
  QVERIFY2(ok, qPrintable(QString("%1: '%2' is not a number").arg(what, field)));
  QVERIFY2(std::abs(value - expected) <= tolerance,
           qPrintable(QString("%1: %2, expected %3").arg(what, field).arg(expected, 0, 'f', 6)));
}

}  // namespace

class TstProgress : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString db_;
  std::vector<SessionSpec> specs_ = threeSessions();
  std::vector<std::int64_t> sessions_;
  QByteArray dbBytes_;

  // The ranges each session's figures use: its own good calibration, else the previous session's.
  std::vector<Expected> expected() const {
    std::vector<Expected> out;
    std::optional<Ranges> ranges;
    for (const SessionSpec& s : specs_) {
      ranges = s.ranges ? s.ranges : ranges;
      out.push_back(expectedFigures(s, ranges));
    }
    return out;
  }

  void expectBadInput(const QStringList& args, const char* command, const char* says) {
    const Run r = cli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.startsWith(QByteArray("reachstim-cli ") + command + ":"), r.err.constData());
    QVERIFY2(r.err.contains(says), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
  }

  // pdfinfo's page count, -1 when it cannot read the file.
  static int pdfinfoPages(const QString& pdf) {
    const Run r = run("pdfinfo", {pdf});
    for (const QByteArray& line : r.out.split('\n')) {
      if (line.startsWith("Pages:")) {
        return line.mid(6).trimmed().toInt();
      }
    }
    return -1;
  }

  // Renders every page at 50 dpi; checks their number and that the first one has ink on it.
  // A missing poppler-utils is a failure (scripts/install-deps.sh installs it), but only of these checks.
  static void checkRenders(const QString& pdf, int pages) {
    for (const char* tool : {"pdfinfo", "pdftoppm"}) {
      QVERIFY2(
          !QStandardPaths::findExecutable(tool).isEmpty(),
          qPrintable(
              QString("%1 (poppler-utils) is not installed; scripts/install-deps.sh installs it").arg(tool)));
    }
    QCOMPARE(pdfinfoPages(pdf), pages);
    const QString prefix = pdf + "-page";
    const Run r = run("pdftoppm", {"-r", "50", "-png", pdf, prefix});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QDir folder = QFileInfo(pdf).dir();
    const QStringList pngs =
        folder.entryList({QFileInfo(prefix).fileName() + "*.png"}, QDir::Files, QDir::Name);
    QCOMPARE(pngs.size(), pages);
    const QImage first(folder.filePath(pngs.first()));
    QVERIFY(!first.isNull());
    QVERIFY(first.width() > 300 && first.height() > 400);  // A4 at 50 dpi is 413 x 585
    int dark = 0;
    for (int y = 0; y < first.height(); ++y) {
      for (int x = 0; x < first.width(); ++x) {
        dark += qGray(first.pixel(x, y)) < 128 ? 1 : 0;
      }
    }
    QVERIFY2(dark > 500, qPrintable(QString("only %1 dark pixels on page 1").arg(dark)));
  }

 private slots:
  void initTestCase() {
    dir_.setAutoRemove(qEnvironmentVariableIsEmpty("REACHSTIM_KEEP_TEST_FILES"));
    db_ = dir_.filePath("clinic.sqlite");
    sessions_ = buildDatabase(db_, specs_);  // the store is closed again on return
    dbBytes_ = bytes(db_);
    QVERIFY(!dbBytes_.isEmpty());
  }

  void progressMatchesTheFiguresWorkedOutFromTheTrials() {
    auto opened = SqlTrialStore::open(db_, OpenOptions{OpenMode::ReadOnly});
    QVERIFY2(opened.ok(), opened.error().c_str());
    auto store = std::move(opened.value());
    auto rows = patientProgress(*store, kPatient);
    QVERIFY2(rows.ok(), rows.error().c_str());
    const auto want = expected();
    QCOMPARE(rows->size(), 3u);
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const SessionProgress& r = (*rows)[i];
      const Expected& e = want[i];
      QCOMPARE(r.session_id, sessions_[i]);
      QCOMPARE(r.date, specs_[i].date);
      QCOMPARE(r.trials, e.trials);
      QCOMPARE(r.completed, e.completed);
      QCOMPARE(r.movements, e.movements);
      compareNumber(QString::number(100 * r.exo_error_m, 'g', 12), e.exoCm, 1e-9, "exo");
      compareNumber(QString::number(100 * r.tracker_error_m, 'g', 12), e.trackerCm, 1e-9, "tracker");
      compareNumber(QString::number(r.task_time_s, 'g', 12), e.taskS, 1e-9, "task");
      compareNumber(QString::number(r.mean_charge_uC, 'g', 12), e.chargeUC, 1e-9, "charge");
      compareNumber(QString::number(100 * r.stimulation_level, 'g', 12), e.levelPercent, 1e-9, "level");
      compareNumber(QString::number(r.charge_per_movement_uCs, 'g', 12), e.dosePerMovement, 1e-9, "dose");
    }
    // The third session stored no calibration: it is measured in the second one's range.
    QVERIFY(std::isfinite((*rows)[2].stimulation_level));
    QVERIFY(!patientProgress(*store, "P-nobody").ok());
  }

  void progressCommandWritesCsvAndPdf() {
    const QString out = dir_.filePath("progress");
    const Run r = cli({"progress", "--db", db_, "--patient", kPatient, "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.json()["sessions"].toInt(), 3);
    const QList<QByteArray> lines = bytes(out + "/progress.csv").trimmed().split('\n');
    QCOMPARE(lines.size(), 4);
    QCOMPARE(QString::fromUtf8(lines[0]),
             QString("session_id,date,trials,completed,movements,exo_error_cm,tracker_error_cm,task_time_s,"
                     "mean_charge_uC,stimulation_level_percent,charge_per_movement_uCs"));
    const auto want = expected();
    for (int i = 0; i < 3; ++i) {
      const QStringList f = fields(lines[i + 1]);
      const Expected& e = want[static_cast<std::size_t>(i)];
      QCOMPARE(f.size(), 11);
      QCOMPARE(f[0].toLongLong(), sessions_[static_cast<std::size_t>(i)]);
      QCOMPARE(f[1], specs_[static_cast<std::size_t>(i)].date.toString(Qt::ISODate));
      QCOMPARE(f[2].toInt(), e.trials);
      QCOMPARE(f[3].toInt(), e.completed);
      QCOMPARE(f[4].toInt(), e.movements);
      compareNumber(f[5], e.exoCm, 5e-4, "exo_error_cm");
      compareNumber(f[6], e.trackerCm, 5e-4, "tracker_error_cm");
      compareNumber(f[7], e.taskS, 5e-4, "task_time_s");
      compareNumber(f[8], e.chargeUC, 5e-5, "mean_charge_uC");
      compareNumber(f[9], e.levelPercent, 5e-4, "stimulation_level_percent");
      compareNumber(f[10], e.dosePerMovement, 5e-5, "charge_per_movement_uCs");
    }
    checkRenders(out + "/progress.pdf", r.json()["pages"].toInt());
    QCOMPARE(bytes(db_), dbBytes_);
  }

  void reportCommandWritesAPdfThatRenders() {
    const QString pdf = dir_.filePath("session1.pdf");
    const Run r = cli({"report", "--db", db_, "--session", QString::number(sessions_[0]), "--out", pdf});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = r.json();
    QCOMPARE(json["patient_code"].toString(), QString(kPatient));
    QCOMPARE(json["trials"].toInt(), 3);
    const int pages = json["pages"].toInt();
    QVERIFY(pages >= 2);  // three trials, each with a table and two plots
    QCOMPARE(json["bytes"].toInteger(), QFileInfo(pdf).size());
    checkRenders(pdf, pages);
    QCOMPARE(bytes(db_), dbBytes_);
  }

  void reportLastIsTheNewestSessionWithATrial() {
    const QString pdf = dir_.filePath("last.pdf");
    const Run r = cli({"report", "--db", db_, "--session", "last", "--out", pdf});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.json()["session_id"].toInteger(), sessions_.back() + 1);  // the other patient's, stored last
    QCOMPARE(r.json()["patient_code"].toString(), QString("P-0099"));
  }

  void badInputIsOneLineAndExitCodeTwo() {
    const QString pdf = dir_.filePath("bad.pdf");
    expectBadInput({"report", "--db", db_, "--session", "999", "--out", pdf}, "report", "999");
    expectBadInput({"report", "--db", db_, "--session", "first", "--out", pdf}, "report", "--session");
    expectBadInput({"report", "--db", db_, "--out", pdf}, "report", "--session");
    expectBadInput({"report", "--db", dir_.filePath("none.sqlite"), "--session", "1", "--out", pdf}, "report",
                   "no database");
    expectBadInput({"progress", "--db", db_, "--patient", "P-nobody", "--out", dir_.filePath("p")},
                   "progress", "P-nobody");
    QVERIFY(!QFileInfo::exists(pdf));
    QVERIFY(!QFileInfo::exists(dir_.filePath("p")));
  }

  void corruptDatabaseIsRefusedAndLeftByteIdentical() {
    QByteArray damaged = dbBytes_;
    damaged.replace(0, 16, QByteArray(16, 'x'));  // no longer a SQLite header
    const QString path = dir_.filePath("damaged.sqlite");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly) && f.write(damaged) == damaged.size());
    f.close();
    expectBadInput({"report", "--db", path, "--session", "1", "--out", dir_.filePath("d.pdf")}, "report", "");
    expectBadInput({"progress", "--db", path, "--patient", kPatient, "--out", dir_.filePath("d")}, "progress",
                   "");
    QCOMPARE(bytes(path), damaged);
    QVERIFY(!QFileInfo::exists(dir_.filePath("d.pdf")));
  }

  void unwritableOutputIsRefused() {
    const QString session = QString::number(sessions_[0]);
    expectBadInput(
        {"report", "--db", db_, "--session", session, "--out", dir_.filePath("no/such/folder/r.pdf")},
        "report", "does not exist");
    expectBadInput({"report", "--db", db_, "--session", session, "--out", "/proc/reachstim-report.pdf"},
                   "report", "cannot write");
    expectBadInput({"report", "--db", db_, "--session", session, "--out", dir_.path()}, "report", "folder");
    expectBadInput({"report", "--db", db_, "--session", session, "--out", db_}, "report", "database");
    expectBadInput({"progress", "--db", db_, "--patient", kPatient, "--out", "/proc/reachstim-progress"},
                   "progress", "cannot");
    QCOMPARE(bytes(db_), dbBytes_);
  }
};

QTEST_MAIN(TstProgress)
#include "tst_progress.moc"
