// A trial exported from the database gives byte for byte the files app/reports writes for the same
// TrialRecord (in a decimal-comma locale too), plus trial.json with the ids and the outcome.
#include "app/reports/trial_files.h"
#include "app/storage/sqlite_trial_store.h"
#include "app/storage/trial_export.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;

class TstTrialExport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::German)); }

  void exportEqualsTheReportWriters() {
    const session::TrialRecord trial = storage_test::richTrial(250);
    const QString direct = dir_.filePath("direct");
    QVERIFY(QDir().mkpath(direct));
    QString error;
    QVERIFY(reports::writeMovementsCsv(direct + "/movements.csv", {trial}, &error));
    QVERIFY(reports::writeTimeseriesCsv(direct + "/timeseries.csv", {trial}, &error));
    QVERIFY(reports::writeEventsCsv(direct + "/events.csv", {trial}, &error));

    auto store = SqliteTrialStore::open(dir_.filePath("export.sqlite"));
    QVERIFY2(store.ok(), store.error().c_str());
    auto id = saveTrialRecord(**store, trial);
    QVERIFY2(id.ok(), id.error().c_str());
    const QString exported = dir_.filePath("exported/trial");
    auto json = exportTrial(**store, *id, exported);
    QVERIFY2(json.ok(), json.error().c_str());

    for (const char* file : {"movements.csv", "timeseries.csv", "events.csv"}) {
      const QByteArray want = storage_test::fileBytes(direct + "/" + file);
      QVERIFY(want.count('\n') > 1);
      QCOMPARE(storage_test::fileBytes(exported + "/" + file), want);
    }
    const QJsonObject written =
        QJsonDocument::fromJson(storage_test::fileBytes(exported + "/trial.json")).object();
    QCOMPARE(written["trial_id"].toInteger(), *id);
    QCOMPARE(written["subject"].toString(), QString("P-0042"));
    QCOMPARE(written["trial"].toInt(), 3);
    QCOMPARE(written["task"].toString(), QString("drinking"));
    QCOMPARE(written["outcome"].toString(), QString("emergency_stop"));
    QCOMPARE(written["running"].toBool(), false);
    QCOMPARE(written["samples"].toInt(), 250);
    QCOMPARE(written["events"].toInt(), 4);
    QCOMPARE(written["movements"].toInt(), 3);
    QVERIFY(written["session_id"].isNull());
    QCOMPARE((*json)["outcome"], written["outcome"]);
    QCOMPARE((*json)["files"].toArray().size(), 4);
  }

  void everyOutcomeIsNamedAsTheContractSays() {
    auto store = SqliteTrialStore::open(dir_.filePath("outcomes.sqlite"));
    QVERIFY(store.ok());
    using session::TrialOutcome;
    const std::pair<TrialOutcome, const char*> cases[] = {{TrialOutcome::Completed, "completed"},
                                                          {TrialOutcome::Aborted, "aborted"},
                                                          {TrialOutcome::EmergencyStop, "emergency_stop"},
                                                          {TrialOutcome::Interrupted, "interrupted"}};
    for (const auto& [outcome, name] : cases) {
      session::TrialRecord trial = storage_test::richTrial(5);
      trial.outcome = outcome;
      auto id = saveTrialRecord(**store, trial);
      QVERIFY(id.ok());
      auto json = exportTrial(**store, *id, dir_.filePath(QString("outcome-%1").arg(name)));
      QVERIFY2(json.ok(), json.error().c_str());
      QCOMPARE((*json)["outcome"].toString(), QString(name));
    }
    QVERIFY(!exportTrial(**store, 999, dir_.filePath("none")).ok());
  }
};

QTEST_GUILESS_MAIN(TstTrialExport)
#include "tst_trial_export.moc"
