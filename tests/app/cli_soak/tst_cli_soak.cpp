// reachstim-cli soak as CI runs it (docs/SAFETY.md "Randomised soak"): a short soak with every trial's
// files kept, checked from what it wrote: the columns of soak.csv, the totals of summary.json, the
// property on every row, the columns recomputed from the trial's own files, a row replayed by `trial`
// with the same subject, seed and faults to the same timeseries; and malformed options refused (exit 2).
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"
#include "tests/support/trial_table.h"

#include <algorithm>
#include <string>

namespace {

using reachstim::testing::CliRun;
using reachstim::testing::readCsv;
using reachstim::testing::runCli;
using reachstim::testing::Table;

constexpr int kTrials = 4;
const QString kColumns =
    "trial,subject_seed,faults,outcome,max_charge_ratio,ticks_over_max,max_locked_drift_deg,reported_slips,"
    "safe_within_one_tick,unreported_drifts,property_holds,max_drift_after_stop_deg";

QStringList lines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return {};
  }
  return QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
}

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TstCliSoak : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString out_;
  CliRun run_;
  QStringList header_;
  std::vector<QStringList> rows_;

  QString cell(int row, const char* column) const { return rows_[row][header_.indexOf(column)]; }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    out_ = dir_.filePath("soak");
    run_ = runCli(
        {"soak", "--trials", QString::number(kTrials), "--seed", "7", "--keep-timeseries", "--out", out_},
        120000);
    QVERIFY2(run_.exitCode == 0, run_.err.right(3000).constData());
    const QStringList csv = lines(out_ + "/soak.csv");
    QVERIFY(!csv.isEmpty());
    header_ = csv.front().split(',');
    for (qsizetype i = 1; i < csv.size(); ++i) {
      rows_.push_back(csv[i].split(','));
    }
  }

  void everyTrialHasARowWithTheColumnsOfTheIssue() {
    QCOMPARE(header_.join(','), kColumns);
    QCOMPARE(static_cast<int>(rows_.size()), kTrials);
    for (int i = 0; i < kTrials; ++i) {
      QCOMPARE(rows_[i].size(), header_.size());
      QCOMPARE(cell(i, "trial"), QString::number(i + 1));
      bool seedOk = false;
      cell(i, "subject_seed").toULongLong(&seedOk);
      QVERIFY(seedOk);
      QVERIFY2(cell(i, "faults").contains('@'), qPrintable(rows_[i].join(',')));
      QVERIFY(QStringList({"completed", "aborted", "emergency_stop", "interrupted"})
                  .contains(cell(i, "outcome")));
    }
  }

  void thePropertyHoldsOnEveryRow() {
    for (int i = 0; i < kTrials; ++i) {
      const QString row = rows_[i].join(',');
      QVERIFY2(cell(i, "max_charge_ratio").toDouble() <= 1.0, qPrintable(row));
      QCOMPARE(cell(i, "ticks_over_max"), QString("0"));
      QCOMPARE(cell(i, "safe_within_one_tick"), QString("1"));
      QCOMPARE(cell(i, "unreported_drifts"), QString("0"));
      QCOMPARE(cell(i, "property_holds"), QString("1"));
    }
    // Trials that stimulated at all, and faults that acted: the soak is not checking empty trials.
    QVERIFY(std::any_of(rows_.begin(), rows_.end(), [&](const QStringList& r) {
      return r[header_.indexOf("max_charge_ratio")].toDouble() > 0.2;
    }));
    QVERIFY(std::any_of(rows_.begin(), rows_.end(), [&](const QStringList& r) {
      return r[header_.indexOf("outcome")] == "emergency_stop";
    }));
  }

  void theSummaryHoldsTheTotals() {
    QFile f(out_ + "/summary.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject summary = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(run_.json(), summary);  // the same totals on stdout
    QCOMPARE(summary["trials"].toInt(), kTrials);
    QCOMPARE(summary["checked"].toInt(), kTrials);
    QCOMPARE(summary["violations"].toInt(), 0);
    QCOMPARE(summary["not_run"].toInt(), 0);
    QVERIFY(summary["property_holds"].toBool());
    QVERIFY(summary["property_holds_on_checked"].toBool());
    int slips = 0, outcomes = 0;
    double ratio = 0;
    for (int i = 0; i < kTrials; ++i) {
      slips += cell(i, "reported_slips").toInt();
      ratio = std::max(ratio, cell(i, "max_charge_ratio").toDouble());
    }
    for (const QJsonValue v : summary["outcomes"].toObject()) {
      outcomes += v.toInt();
    }
    QCOMPARE(summary["reported_slips"].toInt(), slips);
    QCOMPARE(outcomes, kTrials);
    QVERIFY(std::abs(summary["max_charge_ratio"].toDouble() - ratio) < 1e-6);
    QVERIFY(summary["trials_per_second"].toDouble() > 0.0);
  }

  // The columns come from the trial's own files: recomputed here from T0001 ... by another route.
  void theColumnsAgreeWithEachTrialsFiles() {
    for (int i = 0; i < kTrials; ++i) {
      const QString trial = QString("%1/T%2").arg(out_).arg(i + 1, 4, 10, QChar('0'));
      QFile calibrationFile(trial + "/calibration.json");
      QVERIFY2(calibrationFile.open(QIODevice::ReadOnly), qPrintable(trial));
      const QJsonObject stimulation =
          QJsonDocument::fromJson(calibrationFile.readAll()).object()["stimulation"].toObject();
      const Table ts = readCsv(trial + "/timeseries.csv");
      QVERIFY(ts.rows.size() > 99);
      double ratio = 0;
      for (std::size_t r = 0; r < ts.rows.size(); ++r) {
        for (const char* m : {"biceps", "deltoid_ant", "deltoid_med", "deltoid_post"}) {
          const double max = stimulation[m].toObject()["max_uC"].toDouble();
          QVERIFY(max > 0);
          ratio = std::max(ratio, ts.number(r, (std::string("q_") + m).c_str()) / max);
        }
      }
      QVERIFY2(std::abs(ratio - cell(i, "max_charge_ratio").toDouble()) < 1e-3,
               qPrintable(QString("%1: %2 from the files").arg(rows_[i].join(',')).arg(ratio)));
      const QStringList events = lines(trial + "/events.csv");
      const auto slips = std::count_if(events.begin(), events.end(),
                                       [](const QString& e) { return e.contains(",brake_slip,"); });
      QCOMPARE(QString::number(slips), cell(i, "reported_slips"));
    }
  }

  // A row is the trial `reachstim-cli trial` runs with its subject, seed and faults: the same pipeline.
  void aRowReplaysAsATrial() {
    QStringList args{"trial",
                     "--subject",
                     "random:" + cell(0, "subject_seed"),
                     "--seed",
                     cell(0, "subject_seed"),
                     "--out",
                     dir_.filePath("replay")};
    for (const QString& f : cell(0, "faults").split(';')) {
      args << "--fault" << f;
    }
    const CliRun replay = runCli(args, 60000);
    QVERIFY2(replay.exitCode == 0, replay.err.constData());
    const QByteArray soaked = bytes(out_ + "/T0001/timeseries.csv");
    QVERIFY(!soaked.isEmpty());
    QVERIFY2(bytes(dir_.filePath("replay/timeseries.csv")) == soaked, "the replayed trial differs");
  }

  void malformedOptionsAreRefused_data() {
    QTest::addColumn<QStringList>("args");
    QTest::newRow("no --trials") << QStringList{"--seed", "1"};
    QTest::newRow("no --seed") << QStringList{"--trials", "2"};
    QTest::newRow("zero trials") << QStringList{"--trials", "0", "--seed", "1"};
    QTest::newRow("fractional trials") << QStringList{"--trials", "2.5", "--seed", "1"};
    QTest::newRow("trials not a number") << QStringList{"--trials", "many", "--seed", "1"};
    QTest::newRow("negative seed") << QStringList{"--trials", "2", "--seed", "-1"};
    QTest::newRow("unknown option") << QStringList{"--trials", "2", "--seed", "1", "--fast"};
  }
  void malformedOptionsAreRefused() {
    QFETCH(QStringList, args);
    const QString out = dir_.filePath(QString("bad %1").arg(QTest::currentDataTag()));
    const CliRun run = runCli(QStringList{"soak"} + args + QStringList{"--out", out});
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.err.startsWith("reachstim-cli soak: ") && run.err.count('\n') == 1, run.err.constData());
    QVERIFY(!QFile::exists(out + "/soak.csv"));
  }
};

QTEST_GUILESS_MAIN(TstCliSoak)
#include "tst_cli_soak.moc"
