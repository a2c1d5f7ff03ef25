// A trial exported from the database gives byte for byte the files app/reports writes for the same
// TrialRecord (in a decimal-comma locale too), plus trial.json with the ids and the outcome.
#include "app/reports/session_export.h"
#include "app/reports/trial_export.h"
#include "app/reports/trial_files.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "tests/app/storage/storage_test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::reports;
using namespace reachstim::storage;

class TstTrialExport : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale(QLocale::German)); }

  void exportEqualsTheReportWriters() {
    const trials::TrialRecord trial = storage_test::richTrial(250);
    const QString direct = dir_.filePath("direct");
    QVERIFY(QDir().mkpath(direct));
    QString error;
    QVERIFY(reports::writeMovementsCsv(direct + "/movements.csv", {trial}, &error));
    QVERIFY(reports::writeTimeseriesCsv(direct + "/timeseries.csv", {trial}, &error));
    QVERIFY(reports::writeEventsCsv(direct + "/events.csv", {trial}, &error));

    auto store = SqlTrialStore::open(dir_.filePath("export.sqlite"));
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
    QCOMPARE(written["task_success"].toBool(), false);  // not completed
    QCOMPARE(written["task_success_detail"].toObject()["failure"].toString(), QString("not_completed"));
    QCOMPARE((*json)["outcome"], written["outcome"]);
    QCOMPARE((*json)["files"].toArray().size(), 4);
  }

  void everyOutcomeIsNamedAsTheContractSays() {
    auto store = SqlTrialStore::open(dir_.filePath("outcomes.sqlite"));
    QVERIFY(store.ok());
    using trials::TrialOutcome;
    const std::pair<TrialOutcome, const char*> cases[] = {{TrialOutcome::Completed, "completed"},
                                                          {TrialOutcome::Aborted, "aborted"},
                                                          {TrialOutcome::EmergencyStop, "emergency_stop"},
                                                          {TrialOutcome::Interrupted, "interrupted"}};
    for (const auto& [outcome, name] : cases) {
      trials::TrialRecord trial = storage_test::richTrial(5);
      trial.outcome = outcome;
      auto id = saveTrialRecord(**store, trial);
      QVERIFY(id.ok());
      auto json = exportTrial(**store, *id, dir_.filePath(QString("outcome-%1").arg(name)));
      QVERIFY2(json.ok(), json.error().c_str());
      QCOMPARE((*json)["outcome"].toString(), QString(name));
    }
    QVERIFY(!exportTrial(**store, 999, dir_.filePath("none")).ok());
  }

  void sessionExportPutsAllItsTrialsInOneMovementsFile() {
    auto store = SqlTrialStore::open(dir_.filePath("session.sqlite"));
    QVERIFY(store.ok());
    auto patient = (*store)->addPatient(Patient{0, "P-0042", "", {}});
    QVERIFY(patient.ok());
    auto sessionId =
        (*store)->addSession(SessionInfo{0, *patient, QDate(2026, 3, 9), "A. T.", "spring 3", "5x5"});
    auto otherSession = (*store)->addSession(SessionInfo{0, *patient, QDate(2026, 3, 10), "A. T.", "", ""});
    QVERIFY(sessionId.ok() && otherSession.ok());
    Calibration calibration;
    calibration.session_id = *sessionId;
    calibration.kind = "setup";
    calibration.good = true;
    calibration.result = QJsonObject{{"l_u", 0.3}};
    QVERIFY((*store)->addCalibration(calibration).ok());

    std::vector<trials::TrialRecord> trials;
    for (int n = 1; n <= 3; ++n) {
      trials::TrialRecord trial = storage_test::richTrial(20 * n);
      trial.trial = n;
      trial.outcome = n == 2 ? trials::TrialOutcome::Aborted : trials::TrialOutcome::Completed;
      TrialStart start;
      start.session_id = *sessionId;
      QVERIFY(saveTrialRecord(**store, trial, start).ok());
      trials.push_back(trial);
    }
    TrialStart elsewhere;
    elsewhere.session_id = *otherSession;
    QVERIFY(saveTrialRecord(**store, storage_test::richTrial(5), elsewhere).ok());  // not in the export

    const QString out = dir_.filePath("session-export");
    auto json = exportSession(**store, *sessionId, out);
    QVERIFY2(json.ok(), json.error().c_str());
    const QString direct = dir_.filePath("session-direct.csv");
    QString error;
    QVERIFY(reports::writeMovementsCsv(direct, trials, &error));
    QCOMPARE(storage_test::fileBytes(out + "/movements.csv"), storage_test::fileBytes(direct));
    QCOMPARE(storage_test::fileBytes(out + "/movements.csv").count('\n'), 1 + 3 * 3);
    const QJsonObject written =
        QJsonDocument::fromJson(storage_test::fileBytes(out + "/session.json")).object();
    QCOMPARE(written["patient_code"].toString(), QString("P-0042"));
    QCOMPARE(written["date"].toString(), QString("2026-03-09"));
    QCOMPARE(written["trials"].toArray().size(), 3);
    QCOMPARE(written["trials"].toArray()[1].toObject()["outcome"].toString(), QString("aborted"));
    QCOMPARE(written["calibrations"].toArray().size(), 1);
    QVERIFY(!exportSession(**store, 999, dir_.filePath("no-session")).ok());
  }
};

QTEST_GUILESS_MAIN(TstTrialExport)
#include "tst_trial_export.moc"
