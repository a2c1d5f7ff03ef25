// The store on a real PostgreSQL server that the test starts itself (tests/support/postgres_server.h):
// the same export as from a SQLite file, unique patient codes, two workstations recording at once, a
// workstation killed mid-trial, the server restarted mid-trial, a server that stays away (what could not
// be written is said), a wrong password, nothing listening, a newer schema.
#include "app/reports/trial_export.h"
#include "app/storage/schema.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"
#include "tests/support/cli_process.h"
#include "tests/support/postgres_server.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;
using reachstim::testing::PostgresServer;

class TstStoragePostgres : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  PostgresServer server_;
  int databases_ = 0;

  // A fresh, empty database on the server; its URL.
  QString newDatabase() {
    const QString name = QString("clinic%1").arg(++databases_);
    QString error;
    if (!server_.createDatabase(name, &error)) {
      qWarning("%s", qPrintable(error));
      return {};
    }
    return server_.url(name);
  }

  // Starts the recording helper; returns the trial id it prints, 0 on failure.
  static qint64 startHelper(QProcess& helper, const QStringList& args) {
    helper.start(REACHSTIM_BINARY_DIR "/storage_crash_helper", args);
    if (!helper.waitForStarted(30000)) {
      return 0;
    }
    QByteArray line;
    while (!line.contains('\n') && helper.waitForReadyRead(30000)) {
      line += helper.readAllStandardOutput();
    }
    return line.startsWith("recording ") ? line.mid(10).trimmed().toLongLong() : 0;
  }

  // The helper's sidecar: how many samples it had produced, and the last one's time.
  static std::pair<int, double> produced(const QString& sidecar) {
    const QList<QByteArray> last = storage_test::fileBytes(sidecar).simplified().split(' ');
    return last.size() == 2 ? std::pair{last[0].toInt() + 1, last[1].toDouble()} : std::pair{0, 0.0};
  }

  static QByteArray withoutEndTime(const QByteArray& json) {
    QJsonObject object = QJsonDocument::fromJson(json).object();
    if (!object["ended_at"].isString()) {
      return {};
    }
    object.remove("ended_at");
    return QJsonDocument(object).toJson();
  }

 private slots:
  void initTestCase() {
    QString error;
    QVERIFY2(server_.start(&error), qPrintable(error));
  }

  void exportIsIdenticalToTheSqliteExport() {
    const trials::TrialRecord trial = storage_test::richTrial(300);
    TrialStart start;
    start.started_at = QDateTime(QDate(2026, 3, 4), QTime(9, 30, 0, 125), Qt::UTC);
    QStringList folders;
    for (const QString& location : {dir_.filePath("same.sqlite"), newDatabase()}) {
      auto store = SqlTrialStore::open(location);
      QVERIFY2(store.ok(), store.error().c_str());
      QCOMPARE((*store)->schemaVersion(), kLatestSchemaVersion);
      auto id = saveTrialRecord(**store, trial, start);
      QVERIFY2(id.ok(), id.error().c_str());
      folders << dir_.filePath(QString("export-%1").arg(folders.size()));
      auto exported = reports::exportTrial(**store, *id, folders.back());
      QVERIFY2(exported.ok(), exported.error().c_str());
    }
    const QStringList files = QDir(folders[0]).entryList(QDir::Files, QDir::Name);
    QCOMPARE(files, QDir(folders[1]).entryList(QDir::Files, QDir::Name));
    QVERIFY(files.contains("trial.json") && files.contains("timeseries.csv"));
    for (const QString& file : files) {
      QByteArray sqlite = storage_test::fileBytes(folders[0] + "/" + file);
      QVERIFY(!sqlite.isEmpty());
      if (file == "trial.json") {  // the one difference: when each store closed the trial
        sqlite = withoutEndTime(sqlite);
        QCOMPARE(withoutEndTime(storage_test::fileBytes(folders[1] + "/" + file)), sqlite);
        continue;
      }
      const QByteArray server = storage_test::fileBytes(folders[1] + "/" + file);
      QVERIFY2(server == sqlite, qPrintable(file + ":\n" + sqlite.left(600) + "\n---\n" + server.left(600)));
    }
  }

  void patientCodesAreUniqueAcrossTheServer() {
    const QString url = newDatabase();
    auto first = SqlTrialStore::open(url);
    auto second = SqlTrialStore::open(url);  // another workstation
    QVERIFY2(first.ok() && second.ok(), first.ok() ? second.error().c_str() : first.error().c_str());
    Patient patient;
    patient.code = "P-0007";
    QVERIFY((*first)->addPatient(patient).ok());
    auto again = (*second)->addPatient(patient);
    QVERIFY(!again.ok());
    auto found = (*second)->patientByCode("P-0007");
    QVERIFY(found.ok() && found->has_value());
  }

  void twoWorkstationsRecordAtOnceWithoutMixingRows() {
    const QString url = newDatabase();
    QVERIFY(SqlTrialStore::open(url).ok());  // the schema exists before both start
    std::array<QProcess, 2> runs;
    for (int w = 0; w < 2; ++w) {
      runs[w].setProcessEnvironment(reachstim::testing::englishEnvironment());
      runs[w].start(
          REACHSTIM_BINARY_DIR "/reachstim-cli",
          {"trial", "--subject", w == 0 ? "S1" : "S2", "--task", "drinking", "--repeat", "2", "--db", url,
           "--patient", "P-0100", "--out", dir_.filePath(QString("workstation%1").arg(w))});
    }
    for (QProcess& run : runs) {
      QVERIFY(run.waitForFinished(120000));
      QVERIFY2(run.exitStatus() == QProcess::NormalExit && run.exitCode() == 0, run.readAllStandardError());
    }
    // The commands that read take the URL as they take a file, and never print the password.
    const auto check = reachstim::testing::runCli({"db", "check", "--db", url});
    QVERIFY2(check.exitCode == 0, check.out.constData());
    QCOMPARE(check.json()["integrity"].toString(), QString("ok"));
    QCOMPARE(check.json()["trials"].toInt(), 4);
    QVERIFY(!check.out.contains(PostgresServer::kPassword));
    const auto report = reachstim::testing::runCli(
        {"report", "--db", url, "--session", "last", "--out", dir_.filePath("workstations.pdf")});
    QVERIFY2(report.exitCode == 0, report.err.constData());
    const auto progress = reachstim::testing::runCli(
        {"progress", "--db", url, "--patient", "P-0100", "--out", dir_.filePath("progress")});
    QVERIFY2(progress.exitCode == 0, progress.err.constData());
    QCOMPARE(progress.json()["db"].toString(), QString(url).remove(QString(":") + PostgresServer::kPassword));

    auto store = SqlTrialStore::open(url);
    QVERIFY2(store.ok(), store.error().c_str());
    auto patient = (*store)->patientByCode("P-0100");
    QVERIFY(patient.ok() && patient->has_value());
    QCOMPARE((*store)->sessionsOf((*patient)->id)->size(), std::size_t{2});  // one patient, two sessions
    auto stored = (*store)->trials();
    QVERIFY(stored.ok());
    QCOMPARE(stored->size(), std::size_t{4});
    // Each workstation's trials, exported from the server, are exactly what that workstation wrote.
    for (int w = 0; w < 2; ++w) {
      const QString subject = w == 0 ? "S1" : "S2";
      const QByteArray own =
          storage_test::fileBytes(dir_.filePath(QString("workstation%1/timeseries.csv").arg(w)));
      QVERIFY(own.count('\n') > 25);
      QByteArray fromServer;
      for (const TrialInfo& info : *stored) {
        QCOMPARE(info.outcome, trials::TrialOutcome::Completed);
        if (info.subject == subject) {
          const QString out = dir_.filePath(QString("server%1-%2").arg(w).arg(info.id));
          QVERIFY(reports::exportTrial(**store, info.id, out).ok());
          const QByteArray rows = storage_test::fileBytes(out + "/timeseries.csv");
          fromServer += fromServer.isEmpty() ? rows : rows.mid(rows.indexOf('\n') + 1);  // one header
        }
      }
      QCOMPARE(fromServer, own);
    }
  }

  void aKilledWorkstationsTrialReadsInterrupted() {
    const QString url = newDatabase();
    const QString sidecar = dir_.filePath("killed.txt");
    QProcess helper;
    const qint64 trialId = startHelper(helper, {url, sidecar});
    QVERIFY2(trialId > 0, helper.readAllStandardError());
    QTest::qWait(3000);
    {
      auto meanwhile = SqlTrialStore::open(url);  // another workstation starts during the recording
      QVERIFY2(meanwhile.ok(), meanwhile.error().c_str());
      QCOMPARE((*meanwhile)->recoveredTrials(), 0);
      QVERIFY((*meanwhile)->trialInfo(trialId)->running);
    }
    helper.kill();  // SIGKILL
    QVERIFY(helper.waitForFinished(30000));
    const auto [producedCount, lastProduced_s] = produced(sidecar);
    QVERIFY(producedCount > 25);
    // The server drops the dead connection's lock as soon as it sees the socket closed.
    QElapsedTimer waited;
    waited.start();
    int recovered = 0;
    std::unique_ptr<SqlTrialStore> store;
    while (recovered == 0 && waited.elapsed() < 20000) {
      auto opened = SqlTrialStore::open(url);
      QVERIFY2(opened.ok(), opened.error().c_str());
      recovered = (*opened)->recoveredTrials();
      store = std::move(opened.value());
      if (recovered == 0) {
        QTest::qWait(100);
      }
    }
    QCOMPARE(recovered, 1);
    auto trial = store->loadTrial(trialId);
    QVERIFY2(trial.ok(), trial.error().c_str());
    QCOMPARE(trial->outcome, trials::TrialOutcome::Interrupted);
    for (std::size_t k = 0; k < trial->samples.size(); ++k) {
      QCOMPARE(trial->samples[k].time_s, static_cast<double>(k) * kSamplePeriod);
    }
    const double lost_s = lastProduced_s - trial->samples.back().time_s;
    qInfo("produced %d samples up to %.3f s; stored %zu (lost %.3f s)", producedCount, lastProduced_s,
          trial->samples.size(), lost_s);
    QVERIFY2(lost_s >= 0.0 && lost_s < 1.0, qPrintable(QString("lost %1 s").arg(lost_s)));
    QCOMPARE(store->trialInfo(trialId)->end_s, trial->samples.back().time_s);
  }

  void aServerRestartMidTrialLosesNothing() {
    const QString url = newDatabase();
    const QString sidecar = dir_.filePath("restart.txt");
    QProcess helper;
    const qint64 trialId = startHelper(helper, {url, sidecar, "6"});
    QVERIFY2(trialId > 0, helper.readAllStandardError());
    auto viewer = SqlTrialStore::open(url);  // a GUI's connection, open across the restart
    QVERIFY2(viewer.ok(), viewer.error().c_str());
    QTest::qWait(1500);
    QVERIFY(server_.stop());
    QTest::qWait(1500);  // the recorder keeps the samples and retries meanwhile
    QString error;
    QVERIFY2(server_.startServer(&error), qPrintable(error));
    QVERIFY(helper.waitForFinished(60000));
    QVERIFY2(helper.exitStatus() == QProcess::NormalExit && helper.exitCode() == 0,
             helper.readAllStandardError());
    QVERIFY(helper.readAllStandardOutput().contains("waiting for the server at sample"));
    const auto [producedCount, lastProduced_s] = produced(sidecar);
    auto store = SqlTrialStore::open(url);
    QVERIFY2(store.ok(), store.error().c_str());
    auto trial = store.value()->loadTrial(trialId);
    QVERIFY2(trial.ok(), trial.error().c_str());
    QCOMPARE(trial->outcome, trials::TrialOutcome::Completed);
    QCOMPARE(static_cast<int>(trial->samples.size()), producedCount);  // not one lost, none twice
    for (std::size_t k = 0; k < trial->samples.size(); ++k) {
      QCOMPARE(trial->samples[k].time_s, static_cast<double>(k) * kSamplePeriod);
    }
    QCOMPARE(trial->samples.back().time_s, lastProduced_s);
    auto seen = (*viewer)->trialInfo(trialId);  // reconnected by itself
    QVERIFY2(seen.ok(), seen.error().c_str());
    QCOMPARE(seen->samples, static_cast<std::int64_t>(producedCount));
    QCOMPARE(static_cast<int>(trial->events.size()), (producedCount + 24) / 25);
  }

  void aServerThatStaysAwaySaysWhatCouldNotBeWritten() {
    const QString url = newDatabase();
    const QString sidecar = dir_.filePath("away.txt");
    QProcess helper;
    const qint64 trialId = startHelper(helper, {url, sidecar, "3"});
    QVERIFY2(trialId > 0, helper.readAllStandardError());
    QTest::qWait(1000);
    QVERIFY(server_.stop());
    // The trial runs to its end; the recorder then waits RecorderOptions::finish_retry (10 s) in vain.
    QVERIFY(helper.waitForFinished(60000));
    const QByteArray said = helper.readAllStandardError();
    QCOMPARE(helper.exitCode(), 1);
    QVERIFY2(said.contains("samples and") && said.contains("could not be written") &&
                 said.contains("server is unreachable"),
             said.constData());
    QString error;
    QVERIFY2(server_.startServer(&error), qPrintable(error));
    auto store = SqlTrialStore::open(url);  // the helper is gone: its trial is found interrupted
    QVERIFY2(store.ok(), store.error().c_str());
    QCOMPARE((*store)->recoveredTrials(), 1);
    auto info = (*store)->trialInfo(trialId);
    QVERIFY(info.ok());
    QCOMPARE(info->outcome, trials::TrialOutcome::Interrupted);
    QVERIFY(info->samples > 0 && info->samples < produced(sidecar).first);
  }

  void aWrongPasswordIsRefusedWithoutRepeatingIt() {
    const QString url = newDatabase();
    auto store = SqlTrialStore::open(server_.url(url.section('/', -1), "not-the-password"));
    QVERIFY(!store.ok());
    QVERIFY2(store.error().find("password authentication failed") != std::string::npos,
             store.error().c_str());
    QVERIFY(store.error().find("not-the-password") == std::string::npos);
  }

  void nothingListeningIsRefusedQuickly() {
    const int port = PostgresServer::freePortForTests();
    QElapsedTimer took;
    took.start();
    auto store = SqlTrialStore::open(QString("postgresql://nobody:pw@127.0.0.1:%1/none").arg(port));
    QVERIFY(!store.ok());
    QVERIFY2(store.error().find("cannot connect") != std::string::npos, store.error().c_str());
    QVERIFY2(store.error().find("refused") != std::string::npos, store.error().c_str());
    QVERIFY(took.elapsed() < 30000);
    // And a URL that is not one.
    auto bad = SqlTrialStore::open("postgresql://127.0.0.1/db");
    QVERIFY(!bad.ok());
    QVERIFY2(bad.error().find("no user") != std::string::npos, bad.error().c_str());
  }

  void aNewerSchemaIsRefusedAndNotWritten() {
    const QString url = newDatabase();
    std::int64_t runningId = 0;
    {
      auto store = SqlTrialStore::open(url);
      QVERIFY2(store.ok(), store.error().c_str());
      TrialStart start;
      start.subject = "S1";
      start.task = "drinking";
      runningId = (*store)->beginTrial(start).value();  // left running when this store closes
    }
    QString error;
    QVERIFY2(
        server_.sql(url.section('/', -1),
                    "INSERT INTO schema_migrations VALUES (99, 'from the future', '2030-01-01')", &error),
        qPrintable(error));
    auto store = SqlTrialStore::open(url);
    QVERIFY(!store.ok());
    QVERIFY2(store.error().find("newer ReachStim (schema 99") != std::string::npos, store.error().c_str());
    QVERIFY(store.error().find("s3cret") == std::string::npos);  // messages never show the password
    OpenOptions readOnly;
    readOnly.mode = OpenMode::ReadOnly;
    auto viewer = SqlTrialStore::open(url, readOnly);
    QVERIFY2(viewer.ok(), viewer.error().c_str());
    QCOMPARE((*viewer)->schemaVersion(), 99);
    QVERIFY((*viewer)->trialInfo(runningId)->running);  // no recovery ran: nothing was written
    // A read-only connection cannot write even if asked to.
    Patient patient;
    patient.code = "P-0001";
    QVERIFY(!(*viewer)->addPatient(patient).ok());
  }
};

QTEST_GUILESS_MAIN(TstStoragePostgres)
#include "tst_storage_postgres.moc"
