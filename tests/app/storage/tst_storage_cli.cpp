// reachstim-cli export and db check, run as the engineers run them: JSON on stdout; bad input gives one
// line on stderr and exit code 2; db check exits 1 for a damaged file and never changes it.
#include "app/reports/trial_files.h"
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"
#include "tests/support/cli_process.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;

namespace {

using Run = reachstim::testing::CliRun;
using reachstim::testing::runCli;

}  // namespace

class TstStorageCli : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString db_;
  std::int64_t completedId_ = 0;
  std::int64_t interruptedId_ = 0;
  trials::TrialRecord trial_ = storage_test::richTrial(400);

  void expectBadInput(const QStringList& args, const char* command) {
    const Run run = runCli(args);
    QCOMPARE(run.exitCode, 2);
    QVERIFY(run.out.isEmpty());
    QVERIFY2(run.err.startsWith(QByteArray("reachstim-cli ") + command + ":"), run.err.constData());
    QCOMPARE(run.err.count('\n'), 1);
  }

 private slots:
  void initTestCase() {
    db_ = dir_.filePath("clinic.sqlite");
    auto store = SqlTrialStore::open(db_);
    QVERIFY2(store.ok(), store.error().c_str());
    completedId_ = saveTrialRecord(**store, trial_).value();
    // A recording whose process "died": begun, samples written, never finished, lock released.
    TrialStart start;
    start.subject = "P-0042";
    start.trial_number = 4;
    start.task = "drinking";
    interruptedId_ = (*store)->beginTrial(start).value();
    QVERIFY((*store)->appendTelemetry(interruptedId_, std::span(trial_.samples).first(30), {}).ok());
  }

  void exportWritesTheReportFilesOfTheTrial() {
    const QString out = dir_.filePath("export-completed");
    const Run run = runCli({"export", "--db", db_, "--trial", QString::number(completedId_), "--out", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonObject json = run.json();
    QCOMPARE(json["outcome"].toString(), QString("emergency_stop"));
    QCOMPARE(json["trial_id"].toInteger(), completedId_);
    QCOMPARE(json["samples"].toInt(), 400);

    const QString direct = dir_.filePath("direct");
    QVERIFY(QDir().mkpath(direct));
    QString error;
    QVERIFY(reports::writeMovementsCsv(direct + "/movements.csv", {trial_}, &error));
    QVERIFY(reports::writeTimeseriesCsv(direct + "/timeseries.csv", {trial_}, &error));
    QVERIFY(reports::writeEventsCsv(direct + "/events.csv", {trial_}, &error));
    for (const char* file : {"movements.csv", "timeseries.csv", "events.csv"}) {
      QCOMPARE(storage_test::fileBytes(out + "/" + file), storage_test::fileBytes(direct + "/" + file));
    }
    const QJsonObject written =
        QJsonDocument::fromJson(storage_test::fileBytes(out + "/trial.json")).object();
    QCOMPARE(written["outcome"].toString(), QString("emergency_stop"));
    QCOMPARE(written["subject"].toString(), QString("P-0042"));
  }

  void exportLastGivesTheDeadRecordingAsInterrupted() {
    const QString out = dir_.filePath("export-last");
    const Run run = runCli({"export", "--db", db_, "--trial", "last", "--out", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    const QJsonObject json = run.json();
    QCOMPARE(json["trial_id"].toInteger(), interruptedId_);
    QCOMPARE(json["outcome"].toString(), QString("interrupted"));
    QCOMPARE(json["running"].toBool(), false);  // the export's open recovered it
    QCOMPARE(json["samples"].toInt(), 30);
    QCOMPARE(json["trial"].toInt(), 4);
    QCOMPARE(storage_test::fileBytes(out + "/timeseries.csv").count('\n'), 31);  // header + 30 samples
  }

  void exportRefusesBadInput() {
    const QString out = dir_.filePath("bad");
    expectBadInput({"export", "--trial", "last", "--out", out}, "export");
    expectBadInput({"export", "--db", db_, "--out", out}, "export");
    expectBadInput({"export", "--db", db_, "--trial", "last"}, "export");
    expectBadInput({"export", "--db", dir_.filePath("missing.sqlite"), "--trial", "last", "--out", out},
                   "export");
    expectBadInput({"export", "--db", db_, "--trial", "abc", "--out", out}, "export");
    expectBadInput({"export", "--db", db_, "--trial", "-3", "--out", out}, "export");
    expectBadInput({"export", "--db", db_, "--trial", "999", "--out", out}, "export");
    expectBadInput({"export", "--db", db_, "--trial", "last", "--out", out, "--tiral", "1"}, "export");
    const QString garbage = dir_.filePath("garbage.sqlite");
    QVERIFY(storage_test::writeBytes(garbage, QByteArray(5000, '\x5a')));
    expectBadInput({"export", "--db", garbage, "--trial", "last", "--out", out}, "export");
    QCOMPARE(storage_test::fileBytes(garbage), QByteArray(5000, '\x5a'));
  }

  void exportOfASessionAndItsBadInput() {
    const QString path = dir_.filePath("sessions.sqlite");
    std::int64_t sessionId = 0;
    {
      auto store = SqlTrialStore::open(path);
      QVERIFY(store.ok());
      auto patient = (*store)->addPatient(Patient{0, "P-1", "", {}});
      sessionId = (*store)->addSession(SessionInfo{0, *patient, QDate(2026, 4, 1), "", "", ""}).value();
      TrialStart start;
      start.session_id = sessionId;
      for (int n = 1; n <= 2; ++n) {
        QVERIFY(saveTrialRecord(**store, storage_test::richTrial(10), start).ok());
      }
    }
    const QString out = dir_.filePath("session-out");
    const Run run = runCli({"export", "--db", path, "--session", QString::number(sessionId), "--out", out});
    QVERIFY2(run.exitCode == 0, run.err.constData());
    QCOMPARE(run.json()["trials"].toArray().size(), 2);
    QCOMPARE(run.json()["patient_code"].toString(), QString("P-1"));
    QVERIFY(QFileInfo::exists(out + "/session.json"));
    expectBadInput({"export", "--db", path, "--session", "last", "--out", out}, "export");
    expectBadInput({"export", "--db", path, "--session", "77", "--out", out}, "export");
    expectBadInput({"export", "--db", path, "--session", "1", "--trial", "1", "--out", out}, "export");
  }

  void checkReportsVersionAndIntegrityOfAGoodFile() {
    const Run run = runCli({"db", "check", "--db", db_});
    QVERIFY2(run.exitCode == 0, run.out.constData());
    const QJsonObject json = run.json();
    QCOMPARE(json["ok"].toBool(), true);
    QCOMPARE(json["schema_version"].toInt(), kLatestSchemaVersion);
    QCOMPARE(json["latest_schema_version"].toInt(), kLatestSchemaVersion);
    QCOMPARE(json["integrity"].toString(), QString("ok"));
    QCOMPARE(json["trials"].toInt(), 2);
    QCOMPARE(json["running_trials"].toInt(), 0);
  }

  void checkReportsDamageAndLeavesTheFileAlone() {
    // A page in the middle of the samples overwritten: the header and schema still read fine.
    const QString damaged = dir_.filePath("damaged.sqlite");
    {
      auto store = SqlTrialStore::open(damaged);
      QVERIFY(store.ok());
      QVERIFY(saveTrialRecord(**store, storage_test::richTrial(3000)).ok());
    }
    QByteArray bytes = storage_test::fileBytes(damaged);
    QVERIFY(bytes.size() > 40 * 4096);
    bytes.replace(30 * 4096, 4096, QByteArray(4096, '\x77'));
    QVERIFY(storage_test::writeBytes(damaged, bytes));
    Run run = runCli({"db", "check", "--db", damaged});
    QCOMPARE(run.exitCode, 1);
    QJsonObject json = run.json();
    QCOMPARE(json["ok"].toBool(), false);
    QCOMPARE(json["schema_version"].toInt(), kLatestSchemaVersion);
    QVERIFY(json["integrity"].isArray());
    QVERIFY(!json["integrity"].toArray().isEmpty());
    QCOMPARE(storage_test::fileBytes(damaged), bytes);

    const QString garbage = dir_.filePath("check-garbage.sqlite");
    QVERIFY(storage_test::writeBytes(garbage, QByteArray(3000, '\x01')));
    run = runCli({"db", "check", "--db", garbage});
    QCOMPARE(run.exitCode, 1);
    json = run.json();
    QCOMPARE(json["ok"].toBool(), false);
    QVERIFY(json["schema_version"].isNull());
    QVERIFY(json["error"].toString().contains("not a SQLite database"));
    QCOMPARE(storage_test::fileBytes(garbage), QByteArray(3000, '\x01'));

    const QString truncated = dir_.filePath("check-truncated.sqlite");
    QVERIFY(storage_test::writeBytes(truncated, bytes.left(bytes.size() / 3)));
    run = runCli({"db", "check", "--db", truncated});
    QCOMPARE(run.exitCode, 1);
    QVERIFY(run.json()["error"].toString().contains("truncated"));
  }

  void checkRefusesBadInput() {
    expectBadInput({"db"}, "db");
    expectBadInput({"db", "repair", "--db", db_}, "db");
    expectBadInput({"db", "check"}, "db");
    expectBadInput({"db", "check", "--db", dir_.filePath("missing.sqlite")}, "db");
    expectBadInput({"db", "check", "--db", db_, "--fix", "1"}, "db");
  }
};

QTEST_GUILESS_MAIN(TstStorageCli)
#include "tst_storage_cli.moc"
