// A recording process killed with SIGKILL: the next open marks its trial interrupted and keeps every
// sample written, and the samples cover the run up to less than one second before the kill. The helper
// writes the last produced sample to a sidecar file, so the check compares produced with stored data
// instead of relying on timing.
#include "app/storage/sql_trial_store.h"
#include "storage_test_support.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;

class TstStorageCrash : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void killedRecordingIsInterruptedAndKeepsItsSamples() {
    const QString db = dir_.filePath("crash.sqlite");
    const QString sidecar = dir_.filePath("last_sample.txt");
    QProcess helper;
    helper.start(REACHSTIM_BINARY_DIR "/storage_crash_helper", {db, sidecar});
    QVERIFY2(helper.waitForStarted(30000), qPrintable(helper.errorString()));
    QByteArray line;
    while (!line.contains('\n') && helper.waitForReadyRead(30000)) {
      line += helper.readAllStandardOutput();
    }
    QVERIFY2(line.startsWith("recording "), line.constData());
    const qint64 trialId = line.mid(10).trimmed().toLongLong();
    QTest::qWait(3000);  // about 75 samples at 25 Hz
    helper.kill();       // SIGKILL: no destructor, no finishTrial
    QVERIFY(helper.waitForFinished(30000));
    QCOMPARE(helper.exitStatus(), QProcess::CrashExit);

    const QList<QByteArray> last = storage_test::fileBytes(sidecar).simplified().split(' ');
    QCOMPARE(last.size(), 2);
    const int producedCount = last[0].toInt() + 1;
    const double lastProduced_s = last[1].toDouble();
    QVERIFY(producedCount > 1);

    // Before recovery the file shows the trial as still running (read-only open changes nothing).
    {
      OpenOptions readOnly;
      readOnly.mode = OpenMode::ReadOnly;
      auto viewer = SqlTrialStore::open(db, readOnly);
      QVERIFY2(viewer.ok(), viewer.error().c_str());
      QVERIFY((*viewer)->trialInfo(trialId)->running);
    }
    auto store = SqlTrialStore::open(db);
    QVERIFY2(store.ok(), store.error().c_str());
    QCOMPARE((*store)->recoveredTrials(), 1);
    auto info = (*store)->trialInfo(trialId);
    QVERIFY2(info.ok(), info.error().c_str());
    QVERIFY(!info->running);
    QCOMPARE(info->outcome, trials::TrialOutcome::Interrupted);
    auto trial = (*store)->loadTrial(trialId);
    QVERIFY2(trial.ok(), trial.error().c_str());
    QCOMPARE(trial->outcome, trials::TrialOutcome::Interrupted);
    QVERIFY(!trial->samples.empty());
    // Every stored sample is there from the start, without a gap ...
    for (std::size_t k = 0; k < trial->samples.size(); ++k) {
      QCOMPARE(trial->samples[k].time_s, static_cast<double>(k) * kSamplePeriod);
    }
    // ... and the stored run ends less than a second before the last produced sample. The recorder
    // commits every 200 ms (RecorderOptions::batch_period), so a kill usually costs that batch, but the
    // once-a-second sync (and a slow commit) run on the same thread and delay the next commit. Measured in 33
    // runs beside two busy loops on 2 cores: 0.00-0.20 s lost in 32, 0.80 s once (storage README).
    const double lastStored_s = trial->samples.back().time_s;
    qInfo("produced %d samples up to %.3f s; stored %zu up to %.3f s", producedCount, lastProduced_s,
          trial->samples.size(), lastStored_s);
    QVERIFY(lastStored_s <= lastProduced_s);
    QVERIFY2(lastProduced_s - lastStored_s < 1.0,
             qPrintable(QString("lost %1 s").arg(lastProduced_s - lastStored_s)));
    QCOMPARE(info->end_s, lastStored_s);
    QVERIFY(!trial->events.empty());
    auto problems = (*store)->integrityCheck();
    QVERIFY(problems.ok());
    QCOMPARE(*problems, QStringList{"ok"});
  }
};

QTEST_GUILESS_MAIN(TstStorageCrash)
#include "tst_storage_crash.moc"
