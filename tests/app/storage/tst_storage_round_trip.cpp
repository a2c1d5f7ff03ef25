// A TrialRecord through the database and back, field by field; telemetry appended in several batches;
// patients, sessions and the "last good calibration" a new session starts from.
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"
#include "storage_test_support.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::storage;
using storage_test::same;

class TstStorageRoundTrip : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  static void compareTrials(const trials::TrialRecord& got, const trials::TrialRecord& want) {
    QCOMPARE(got.subject, want.subject);
    QCOMPARE(got.trial, want.trial);
    QCOMPARE(got.task, want.task);
    QCOMPARE(got.outcome, want.outcome);
    QCOMPARE(got.samples.size(), want.samples.size());
    for (std::size_t i = 0; i < want.samples.size(); ++i) {
      const TelemetryRecord& a = got.samples[i];
      const TelemetryRecord& b = want.samples[i];
      QCOMPARE(a.time_s, b.time_s);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        QCOMPARE(a.angles[j], b.angles[j]);
        QVERIFY2(same(a.reference[j], b.reference[j]), qPrintable(QString("sample %1 ref %2").arg(i).arg(j)));
        QCOMPARE(a.brakes_locked[j], b.brakes_locked[j]);
        QCOMPARE(a.tracker_k[j], b.tracker_k[j]);
      }
      for (std::size_t m = 0; m < kMuscleCount; ++m) {
        QCOMPARE(a.charge_uC[m], b.charge_uC[m]);
      }
      QCOMPARE(a.tracker_valid, b.tracker_valid);
      QCOMPARE(a.movement, b.movement);
      QCOMPARE(a.active_joint, b.active_joint);
      QCOMPARE(a.phase, b.phase);
    }
    QCOMPARE(got.events.size(), want.events.size());
    for (std::size_t i = 0; i < want.events.size(); ++i) {
      QCOMPARE(got.events[i].time_s, want.events[i].time_s);
      QCOMPARE(got.events[i].kind, want.events[i].kind);
      QCOMPARE(QByteArray(got.events[i].detail.data()), QByteArray(want.events[i].detail.data()));
      QVERIFY(got.events[i].detail == want.events[i].detail);  // the whole fixed buffer, NUL padding too
    }
    QCOMPARE(got.movements.size(), want.movements.size());
    for (std::size_t i = 0; i < want.movements.size(); ++i) {
      const trials::MovementResult& a = got.movements[i];
      const trials::MovementResult& b = want.movements[i];
      QCOMPARE(a.name, b.name);
      QCOMPARE(a.start_s, b.start_s);
      QCOMPARE(a.end_s, b.end_s);
      QCOMPARE(a.active_s, b.active_s);
      QCOMPARE(a.target_g, b.target_g);
      QCOMPARE(a.exo_g, b.exo_g);
      QCOMPARE(a.tracker_g, b.tracker_g);
      QCOMPARE(a.tracker_valid, b.tracker_valid);
      QCOMPARE(a.slips, b.slips);
      QCOMPARE(a.corrections, b.corrections);
      QCOMPARE(a.outcome, b.outcome);
    }
  }

 private slots:
  void everyFieldSurvivesTheRoundTrip() {
    const QString path = dir_.filePath("round.sqlite");
    const trials::TrialRecord trial = storage_test::richTrial();
    std::int64_t id = 0;
    {
      auto store = SqlTrialStore::open(path);
      QVERIFY2(store.ok(), store.error().c_str());
      auto saved = saveTrialRecord(**store, trial);
      QVERIFY2(saved.ok(), saved.error().c_str());
      id = *saved;
    }
    auto store = SqlTrialStore::open(path);  // a new connection: nothing comes from a cache
    QVERIFY(store.ok());
    auto loaded = loadTrialRecord(**store, id);
    QVERIFY2(loaded.ok(), loaded.error().c_str());
    compareTrials(*loaded, trial);
    auto info = (*store)->trialInfo(id);
    QVERIFY(info.ok());
    QVERIFY(!info->running);
    QCOMPARE(info->samples, 60);
    QCOMPARE(info->events, 4);
    QCOMPARE(info->movements, 3);
    QCOMPARE(info->end_s, trial.samples.back().time_s);
    QVERIFY(info->ended_at.isValid());
  }

  void telemetryInBatchesKeepsItsOrder() {
    auto store = SqlTrialStore::open(dir_.filePath("batches.sqlite"));
    QVERIFY(store.ok());
    const trials::TrialRecord trial = storage_test::richTrial(100);
    TrialStart start;
    start.subject = "S1";
    start.task = "drinking";
    auto id = (*store)->beginTrial(start);
    QVERIFY2(id.ok(), id.error().c_str());
    auto running = (*store)->trialInfo(*id);
    QVERIFY(running.ok());
    QVERIFY(running->running);
    QCOMPARE(running->outcome, trials::TrialOutcome::Interrupted);  // until finished
    const std::span<const TelemetryRecord> all(trial.samples);
    for (std::size_t from = 0; from < all.size(); from += 7) {
      const std::size_t n = std::min<std::size_t>(7, all.size() - from);
      const std::span<const Event> events = from / 7 < trial.events.size()
                                                ? std::span<const Event>(&trial.events[from / 7], 1)
                                                : std::span<const Event>();
      QVERIFY((*store)->appendTelemetry(*id, all.subspan(from, n), events).ok());
    }
    TrialEnd end;
    end.outcome = trials::TrialOutcome::Completed;
    end.movements = trial.movements;
    end.samples_dropped = 3;
    QVERIFY((*store)->finishTrial(*id, end).ok());
    auto loaded = (*store)->loadTrial(*id);
    QVERIFY(loaded.ok());
    trials::TrialRecord want = trial;
    want.subject = "S1";
    want.trial = 1;
    want.outcome = trials::TrialOutcome::Completed;
    compareTrials(*loaded, want);
    QCOMPARE((*store)->trialInfo(*id)->samples_dropped, 3u);
    // A closed trial takes no more samples and cannot be finished twice.
    QVERIFY(!(*store)->appendTelemetry(*id, all.subspan(0, 1), {}).ok());
    QVERIFY(!(*store)->finishTrial(*id, end).ok());
    QVERIFY(!(*store)->loadTrial(*id + 100).ok());
  }

  void patientsSessionsAndTheLastGoodCalibration() {
    auto store = SqlTrialStore::open(dir_.filePath("patients.sqlite"));
    QVERIFY(store.ok());
    Patient p;
    p.code = "P-0042";
    p.notes = "C4 incomplete; prefers the left side of the table";
    auto pid = (*store)->addPatient(p);
    QVERIFY2(pid.ok(), pid.error().c_str());
    QVERIFY(!(*store)->addPatient(p).ok());          // codes are unique
    QVERIFY(!(*store)->addPatient(Patient{}).ok());  // and required
    auto found = (*store)->patientByCode("P-0042");
    QVERIFY(found.ok() && found->has_value());
    QCOMPARE((*found)->notes, p.notes);
    QVERIFY(!(*store)->patientByCode("P-9999")->has_value());
    // Only the code is required: unset notes and session texts are stored (and read back) empty.
    Patient bare;
    bare.code = "P-0043";
    auto bareId = (*store)->addPatient(bare);
    QVERIFY2(bareId.ok(), bareId.ok() ? "" : bareId.error().c_str());
    QCOMPARE((*store)->patientByCode("P-0043")->value().notes, QString(""));
    SessionInfo bareSession;
    bareSession.patient_id = *bareId;
    auto bareSessionId = (*store)->addSession(bareSession);
    QVERIFY2(bareSessionId.ok(), bareSessionId.ok() ? "" : bareSessionId.error().c_str());
    QCOMPARE((*store)->sessionById(*bareSessionId)->therapist, QString(""));

    SessionInfo s1{0, *pid, QDate(2026, 3, 2), "A. Therapist", "spring 3, cuff M", "5x5 cm biceps"};
    SessionInfo s2{0, *pid, QDate(2026, 3, 9), "B. Therapist", "spring 2", "5x9 cm deltoid"};
    auto sid1 = (*store)->addSession(s1);
    auto sid2 = (*store)->addSession(s2);
    QVERIFY(sid1.ok() && sid2.ok());
    auto sessions = (*store)->sessionsOf(*pid);
    QVERIFY(sessions.ok());
    QCOMPARE(sessions->size(), 2u);
    QCOMPARE((*sessions)[1].exoskeleton_notes, QString("spring 2"));
    QCOMPARE((*sessions)[0].date, QDate(2026, 3, 2));

    QVERIFY(!(*store)->lastGoodCalibration(*pid, "setup")->has_value());
    const auto calibration = [&](std::int64_t session, bool good, double lu, int minutes) {
      Calibration c;
      c.session_id = session;
      c.kind = "setup";
      c.format_version = 2;
      c.good = good;
      c.result = QJsonObject{{"l_u", lu}, {"thresholds_uC", QJsonArray{1.0, 2.0}}};
      c.created_at = QDateTime(QDate(2026, 3, 9), QTime(9, minutes), Qt::UTC);
      return (*store)->addCalibration(c);
    };
    QVERIFY(calibration(*sid1, true, 0.30, 0).ok());
    QVERIFY(calibration(*sid2, true, 0.31, 10).ok());
    QVERIFY(calibration(*sid2, false, 0.99, 20).ok());  // rejected by the therapist: never the start
    auto last = (*store)->lastGoodCalibration(*pid, "setup");
    QVERIFY2(last.ok(), last.error().c_str());
    QVERIFY(last->has_value());
    QCOMPARE((*last)->session_id, *sid2);
    QCOMPARE((*last)->format_version, 2);
    QCOMPARE((*last)->result["l_u"].toDouble(), 0.31);
    QCOMPARE((*last)->result["thresholds_uC"].toArray().size(), 2);

    TrialStart start;
    start.session_id = *sid2;
    start.subject = "P-0042";
    start.task = "drinking";
    auto tid = (*store)->beginTrial(start);
    QVERIFY(tid.ok());
    QCOMPARE((*store)->trials(*sid2)->size(), 1u);
    QCOMPARE((*store)->trials(*sid1)->size(), 0u);
    QCOMPARE((*store)->trials()->front().session_id, *sid2);
    QCOMPARE((*store)->lastTrialId().value(), *tid);
  }
};

QTEST_GUILESS_MAIN(TstStorageRoundTrip)
#include "tst_storage_round_trip.moc"
