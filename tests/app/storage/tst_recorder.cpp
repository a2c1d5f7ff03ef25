// The recorder drains the tick's queues into the database while a producer pushes: everything arrives in
// order; a full queue's losses are counted and stored with the trial; a failing disk is reported
// through the accessor and the callback; an unfinished trial is closed as interrupted; a second
// connection opened during a recording does not mistake the live trial for a dead one.
#include "app/storage/recorder.h"
#include "storage_test_support.h"

#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <memory>
#include <thread>

using namespace reachstim;
using namespace reachstim::storage;
using namespace std::chrono_literals;

namespace {

using Telemetry = SpscQueue<TelemetryRecord, 4096>;
using Events = SpscQueue<Event, 512>;

TrialStart startOf(const char* subject) {
  TrialStart start;
  start.subject = subject;
  start.trial_number = 2;
  start.task = "drinking";
  return start;
}

RecorderOptions fast() {
  RecorderOptions o;
  o.batch_period = 10ms;
  o.durable_period = 50ms;
  return o;
}

TelemetryRecord sampleAt(int k) {
  TelemetryRecord s;
  s.time_s = k * kSamplePeriod;
  s.angles = {0.001 * k, -0.002 * k, 1.0};
  return s;
}

std::unique_ptr<SqlTrialStore> openStore(const QString& path) {
  auto store = SqlTrialStore::open(path);
  return store ? std::move(store.value()) : nullptr;
}

}  // namespace

class TstRecorder : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void recordsEverythingInOrderWhileTheProducerPushes() {
    const QString path = dir_.filePath("record.sqlite");
    auto telemetry = std::make_unique<Telemetry>();
    auto events = std::make_unique<Events>();
    Recorder recorder(storeAt(path), *telemetry, *events, fast());
    QVERIFY(!recorder.recording());
    auto id = recorder.beginTrial(startOf("S2"));
    QVERIFY2(id.ok(), id.error().c_str());
    QVERIFY(recorder.recording());
    std::thread producer([&] {
      for (int k = 0; k < 1000; ++k) {
        telemetry->tryPush(sampleAt(k));
        if (k % 100 == 0) {
          events->tryPush(Event::make(k * kSamplePeriod, EventKind::PhaseChange, "step %d", k));
        }
        if (k % 50 == 0) {
          std::this_thread::sleep_for(2ms);  // several batches, not one
        }
      }
    });
    producer.join();
    const auto movements = storage_test::richTrial(1).movements;
    auto finished = recorder.finishTrial(trials::TrialOutcome::Completed, movements);
    QVERIFY2(finished.ok(), finished.error().c_str());
    QVERIFY(!recorder.recording());
    QCOMPARE(recorder.samplesWritten(), 1000u);
    QCOMPARE(recorder.eventsWritten(), 10u);
    QCOMPARE(recorder.samplesDropped(), 0u);
    QVERIFY(!recorder.writeFailed());

    auto store = openStore(path);
    QVERIFY(store);
    auto trial = store->loadTrial(*id);
    QVERIFY2(trial.ok(), trial.error().c_str());
    QCOMPARE(trial->outcome, trials::TrialOutcome::Completed);
    QCOMPARE(trial->subject, std::string("S2"));
    QCOMPARE(trial->trial, 2);
    QCOMPARE(trial->samples.size(), 1000u);
    for (int k = 0; k < 1000; ++k) {
      QCOMPARE(trial->samples[static_cast<std::size_t>(k)].time_s, k * kSamplePeriod);
    }
    QCOMPARE(trial->events.size(), 10u);
    QCOMPARE(QByteArray(trial->events[3].detail.data()), QByteArray("step 300"));
    QCOMPARE(trial->movements.size(), movements.size());
    QVERIFY(!store->trialInfo(*id)->running);
  }

  void aProducerFasterThanOneBatchLosesNothing() {
    // The in-memory bound is far below what arrives per batch: the recorder must keep draining and
    // writing, and only pushes the queue refused count as dropped.
    const QString path = dir_.filePath("fast-producer.sqlite");
    auto telemetry = std::make_unique<SpscQueue<TelemetryRecord, 256>>();
    Events events;
    RecorderOptions options = fast();
    options.max_backlog = 64;
    Recorder recorder(storeAt(path), *telemetry, events, options);
    QVERIFY(recorder.beginTrial(startOf("S1")).ok());
    std::uint64_t refused = 0;
    for (int k = 0; k < 5000;) {
      if (telemetry->tryPush(sampleAt(k))) {
        ++k;
      } else {
        ++refused;
        std::this_thread::yield();
      }
    }
    QVERIFY(recorder.finishTrial(trials::TrialOutcome::Completed, {}).ok());
    QCOMPARE(recorder.samplesWritten(), 5000u);
    QCOMPARE(recorder.samplesDropped(), refused);
    auto trial = openStore(path)->loadTrial(recorder.trialId());
    QVERIFY(trial.ok());
    QCOMPARE(trial->samples.size(), 5000u);
    QCOMPARE(trial->samples.back().time_s, 4999 * kSamplePeriod);
  }

  void aVirtualClockDriverWaitsInsteadOfDropping() {
    // A headless trial forwards what it drains into the recorder's queue far faster than 25 Hz.
    const QString path = dir_.filePath("virtual-clock.sqlite");
    auto telemetry = std::make_unique<SpscQueue<TelemetryRecord, 128>>();
    Events events;
    Recorder recorder(storeAt(path), *telemetry, events, fast());
    QVERIFY(recorder.beginTrial(startOf("S1")).ok());
    for (int k = 0; k < 3000; ++k) {
      pushWaiting(*telemetry, sampleAt(k));
      if (k % 300 == 0) {
        pushWaiting(events, Event::make(k * kSamplePeriod, EventKind::Info, "k=%d", k));
      }
    }
    QVERIFY(recorder.finishTrial(trials::TrialOutcome::Completed, {}).ok());
    QCOMPARE(recorder.samplesDropped(), 0u);
    QCOMPARE(recorder.samplesWritten(), 3000u);
    QCOMPARE(recorder.eventsWritten(), 10u);
  }

  void queueOverflowIsCountedAndStoredWithTheTrial() {
    const QString path = dir_.filePath("overflow.sqlite");
    SpscQueue<TelemetryRecord, 16> tiny;
    Events events;
    RecorderOptions slow;
    slow.batch_period = 1h;  // nothing drains before finishTrial: the producer overruns the ring
    Recorder recorder(storeAt(path), tiny, events, slow);
    QVERIFY(recorder.beginTrial(startOf("S3")).ok());
    for (int k = 0; k < 100; ++k) {
      tiny.tryPush(sampleAt(k));  // never blocks: 84 pushes are refused
    }
    QCOMPARE(recorder.samplesDropped(), 84u);
    QVERIFY(recorder.finishTrial(trials::TrialOutcome::Aborted, {}).ok());
    QCOMPARE(recorder.samplesWritten(), 16u);
    auto store = openStore(path);
    auto info = store->trialInfo(recorder.trialId());
    QVERIFY(info.ok());
    QCOMPARE(info->samples, 16);
    QCOMPARE(info->samples_dropped, 84u);
    QCOMPARE(info->outcome, trials::TrialOutcome::Aborted);
  }

  void writeFailureIsReportedAndCommittedSamplesSurvive() {
    const QString path = dir_.filePath("full.sqlite");
    { QVERIFY(openStore(path)); }
    OpenOptions capped;
    capped.max_page_count = 60;  // the disk fills after a few thousand samples
    auto telemetry = std::make_unique<Telemetry>();
    Events events;
    Recorder recorder(storeAt(path, capped), *telemetry, events, fast());
    std::atomic<int> calls{0};
    std::string message;
    recorder.onWriteFailure([&](const std::string& m) {
      message = m;
      calls.fetch_add(1);
    });
    QVERIFY(recorder.beginTrial(startOf("S4")).ok());
    int k = 0;
    while (!recorder.writeFailed() && k < 1'000'000) {
      if (telemetry->tryPush(sampleAt(k))) {
        ++k;
      }
      if (k % 20 == 0) {
        std::this_thread::sleep_for(1ms);  // small batches, so several commit before the file is full
      }
    }
    QVERIFY(recorder.writeFailed());
    QVERIFY2(QString::fromStdString(recorder.lastError()).contains("full"), recorder.lastError().c_str());
    const std::uint64_t written = recorder.samplesWritten();
    QVERIFY(written > 0);
    auto finished = recorder.finishTrial(trials::TrialOutcome::Completed, {});
    QVERIFY(!finished.ok());  // the trial could not be closed: it stays running in the file
    QCOMPARE(calls.load(), 1);
    QVERIFY(QString::fromStdString(message).contains("full"));

    auto store = openStore(path);  // no cap now: "space was freed"
    QVERIFY(store);
    QCOMPARE(store->recoveredTrials(), 1);
    auto info = store->trialInfo(recorder.trialId());
    QCOMPARE(info->outcome, trials::TrialOutcome::Interrupted);
    QCOMPARE(static_cast<std::uint64_t>(info->samples), written);
  }

  void anUnfinishedTrialIsClosedAsInterrupted() {
    const QString path = dir_.filePath("unfinished.sqlite");
    Telemetry telemetry;
    Events events;
    std::int64_t id = 0;
    {
      Recorder recorder(storeAt(path), telemetry, events, fast());
      id = recorder.beginTrial(startOf("S5")).value();
      for (int k = 0; k < 10; ++k) {
        telemetry.tryPush(sampleAt(k));
      }
    }
    auto store = openStore(path);
    auto info = store->trialInfo(id);
    QVERIFY(info.ok());
    QVERIFY(!info->running);
    QCOMPARE(info->outcome, trials::TrialOutcome::Interrupted);
    QCOMPARE(info->samples, 10);
    QCOMPARE(store->recoveredTrials(), 0);  // closed by the recorder, not by recovery
  }

  void aSecondConnectionLeavesTheLiveTrialRunning() {
    const QString path = dir_.filePath("live.sqlite");
    Telemetry telemetry;
    Events events;
    Recorder recorder(storeAt(path), telemetry, events, fast());
    auto id = recorder.beginTrial(startOf("S1"));
    QVERIFY(id.ok());
    telemetry.tryPush(sampleAt(0));
    {
      auto viewer = openStore(path);  // e.g. the GUI's own connection while the recorder writes
      QVERIFY(viewer);
      QCOMPARE(viewer->recoveredTrials(), 0);
      QVERIFY(viewer->trialInfo(*id)->running);
    }
    QVERIFY(recorder.finishTrial(trials::TrialOutcome::Completed, {}).ok());
    QCOMPARE(openStore(path)->trialInfo(*id)->outcome, trials::TrialOutcome::Completed);
  }

  void aStoreThatCannotOpenFailsBeginTrialCleanly() {
    const QString path = dir_.filePath("garbage.sqlite");
    QVERIFY(storage_test::writeBytes(path, QByteArray(4096, 'x')));
    Telemetry telemetry;
    Events events;
    Recorder recorder(storeAt(path), telemetry, events, fast());
    auto id = recorder.beginTrial(startOf("S1"));
    QVERIFY(!id.ok());
    QVERIFY2(QString::fromStdString(id.error()).contains("not a SQLite database"), id.error().c_str());
    QVERIFY(!recorder.recording());
    QVERIFY(!recorder.finishTrial(trials::TrialOutcome::Completed, {}).ok());
    QCOMPARE(storage_test::fileBytes(path), QByteArray(4096, 'x'));
  }
};

QTEST_GUILESS_MAIN(TstRecorder)
#include "tst_recorder.moc"
