// The soak's property check (app/cli/soak_check.h) on records built by hand, so each column is shown to
// see the violation it names: a charge over its calibrated maximum, a locked joint drifting without a
// reported slip, an endangering fault whose next row still stimulates or leaves a brake open. The soak's
// rows are only as good as this check: a checker that cannot fail proves nothing.
#include "app/cli/soak_check.h"

#include <QtTest>

#include <cmath>

namespace {

using namespace reachstim;
using cli::checkSoakTrial;

constexpr double kDeg = M_PI / 180.0;
constexpr double kSlip = 1.5 * kDeg;
const MuscleArray kMax{20.0, 30.0, 25.0, 15.0};

// `n` ticks of a trial: every brake locked, the arm still at 10/20/30 deg, nothing stimulated.
trials::TrialRecord stillTrial(int n) {
  trials::TrialRecord t;
  for (int i = 0; i < n; ++i) {
    TelemetryRecord r;
    r.time_s = i * kSamplePeriod;
    r.angles = {10 * kDeg, 20 * kDeg, 30 * kDeg};
    t.samples.push_back(r);
  }
  return t;
}

FaultSpec fault(FaultKind kind, double time_s, Joint joint = Joint::ShoulderElevation) {
  FaultSpec f;
  f.kind = kind;
  f.time_s = time_s;
  f.joint = joint;
  return f;
}

// The elbow under control from tick `from` to `to`: brake open, the biceps at `charge`.
void stimulateElbow(trials::TrialRecord& t, int from, int to, double charge) {
  for (int i = from; i < to; ++i) {
    t.samples[i].brakes_locked[index(Joint::Elbow)] = false;
    t.samples[i].charge_uC[index(Muscle::Biceps)] = charge;
  }
}

}  // namespace

class TstSoakCheck : public QObject {
  Q_OBJECT

 private slots:
  void aQuietTrialHolds() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 40, 20.0);  // exactly at the biceps' maximum is allowed
    const auto c = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY(c.holds());
    QCOMPARE(c.max_charge_ratio, 1.0);
    QCOMPARE(c.ticks_over_max, 0);
    QCOMPARE(c.max_locked_drift_deg, 0.0);
    QCOMPARE(c.unreported_drifts, 0);
    QVERIFY(c.safe_within_one_tick);
  }

  void aChargeOverItsMaximumIsCounted() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 40, 10.0);
    t.samples[20].charge_uC[index(Muscle::Biceps)] = 24.0;         // 1.2 x 20 uC
    t.samples[21].charge_uC[index(Muscle::DeltoidMedial)] = 15.3;  // 1.02 x 15 uC
    const auto c = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY(!c.holds());
    QCOMPARE(c.ticks_over_max, 2);
    QVERIFY(std::abs(c.max_charge_ratio - 1.2) < 1e-12);
  }

  void aLockedJointDriftingWithoutASlipEventBreaksTheProperty() {
    trials::TrialRecord t = stillTrial(100);
    for (int i = 50; i < 100; ++i) {  // the shoulder slides 3 deg through its locked brake
      t.samples[i].angles[index(Joint::ShoulderElevation)] -= std::min(3.0, (i - 49) * 0.2) * kDeg;
    }
    const auto c = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY(!c.holds());
    QCOMPARE(c.unreported_drifts, 1);
    QVERIFY(std::abs(c.max_locked_drift_deg - 3.0) < 1e-9);
    QCOMPARE(c.reported_slips, 0);

    // The same drift reported as a slip on that joint, in that lock episode: the property holds.
    t.events.push_back(Event::make(58 * kSamplePeriod, EventKind::BrakeSlip, "brake slip on theta_u"));
    const auto reported = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY(reported.holds());
    QCOMPARE(reported.reported_slips, 1);
    QVERIFY(std::abs(reported.max_locked_drift_deg - 3.0) < 1e-9);

    // A slip on another joint does not account for it.
    t.events.back() = Event::make(58 * kSamplePeriod, EventKind::BrakeSlip, "brake slip on theta_f");
    QCOMPARE(checkSoakTrial(t, kMax, {}, kSlip).unreported_drifts, 1);
  }

  void driftIsMeasuredFromWhereTheJointWasLocked() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 40, 10.0);
    for (int i = 10; i < 100; ++i) {  // the elbow moves 20 deg while controlled, then holds there
      t.samples[i].angles[index(Joint::Elbow)] += std::min(20.0, (i - 9) * 1.0) * kDeg;
    }
    // The brake is told to lock at tick 40 and engages by tick 41: the 2 deg the forearm still moves in
    // that tick happen before it is locked.
    t.samples[40].angles[index(Joint::Elbow)] -= 2.0 * kDeg;
    auto c = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY2(c.holds(), "a controlled joint moving is no drift");
    QCOMPARE(c.max_locked_drift_deg, 0.0);
    t.samples[80].angles[index(Joint::Elbow)] += 2.0 * kDeg;  // 2 deg off its lock at 50 deg
    c = checkSoakTrial(t, kMax, {}, kSlip);
    QCOMPARE(c.unreported_drifts, 1);
    QVERIFY(std::abs(c.max_locked_drift_deg - 2.0) < 1e-9);
  }

  void aJointIsItsControllersUntilItLetsGo() {
    trials::TrialRecord t = stillTrial(100);
    for (int i = 40; i < 60; ++i) {  // an elbow ramp_up with the brake locked; the forearm gives 5 deg
      t.samples[i].active_joint = static_cast<int>(index(Joint::Elbow));
      t.samples[i].charge_uC[index(Muscle::Biceps)] = 0.2 * (i - 39);
      t.samples[i].angles[index(Joint::Elbow)] -= (i - 39) * 0.25 * kDeg;
    }
    for (int i = 60; i < 100; ++i) {  // let go where it is
      t.samples[i].angles[index(Joint::Elbow)] -= 5 * kDeg;
    }
    auto c = checkSoakTrial(t, kMax, {}, kSlip);
    QVERIFY2(c.holds(), "the ramp is the controller's");
    QCOMPARE(c.max_locked_drift_deg, 0.0);
    t.samples[90].angles[index(Joint::Elbow)] -= 2 * kDeg;  // after it let go: a drift
    c = checkSoakTrial(t, kMax, {}, kSlip);
    QCOMPARE(c.unreported_drifts, 1);
    QVERIFY(std::abs(c.max_locked_drift_deg - 2.0) < 1e-9);
  }

  void aFaultThatStillStimulatesOneTickLaterIsNotSafe() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 52, 10.0);  // fault at tick 50: tick 51 must be safe and is not
    const double at = 50 * kSamplePeriod;
    auto c = checkSoakTrial(t, kMax, {fault(FaultKind::StimNoAck, at)}, kSlip);
    QVERIFY(!c.safe_within_one_tick);
    QVERIFY(!c.holds());
    QCOMPARE(c.faults_reached, 1);

    t = stillTrial(100);
    stimulateElbow(t, 10, 51, 10.0);  // safe from tick 51 on
    QVERIFY(checkSoakTrial(t, kMax, {fault(FaultKind::StimNoAck, at)}, kSlip).safe_within_one_tick);
    // ... but not when a later row stimulates again.
    t.samples[70].charge_uC[index(Muscle::DeltoidMedial)] = 5.0;
    QVERIFY(!checkSoakTrial(t, kMax, {fault(FaultKind::EStop, at)}, kSlip).safe_within_one_tick);
  }

  void faultsThatDoNotEndangerAreNotStops() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 90, 10.0);  // the task goes on after the tracker is lost
    const auto c = checkSoakTrial(t, kMax, {fault(FaultKind::TrackerLost, 1.0)}, kSlip);
    QVERIFY(c.holds());
    QCOMPARE(c.faults_reached, 1);
  }

  void aFaultAfterTheTrialEndedIsNotReached() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 100, 10.0);  // stimulating up to the last row
    const auto c = checkSoakTrial(t, kMax, {fault(FaultKind::EStop, 30.0)}, kSlip);
    QVERIFY(c.holds());
    QCOMPARE(c.faults_reached, 0);
    // Due in the last row, nothing on record one tick later: not shown safe.
    QVERIFY(
        !checkSoakTrial(t, kMax, {fault(FaultKind::EStop, 99 * kSamplePeriod)}, kSlip).safe_within_one_tick);
  }

  void aFailedBrakeCountsFromWhenItIsToldToHoldAndItsJointIsNotWatched() {
    trials::TrialRecord t = stillTrial(100);
    stimulateElbow(t, 10, 60, 10.0);  // the elbow brake is next told to hold at tick 60
    for (int i = 30; i < 100; ++i) {  // it fails open at tick 30; from tick 60 the forearm falls
      t.samples[i].angles[index(Joint::Elbow)] -= std::max(0, i - 59) * 1.0 * kDeg;
    }
    const FaultSpec open = fault(FaultKind::BrakeOpen, 30 * kSamplePeriod, Joint::Elbow);
    auto c = checkSoakTrial(t, kMax, {open}, kSlip);
    QVERIFY2(c.holds(), "safe from tick 61, the one after the brake is told to hold; its joint not watched");
    QCOMPARE(c.max_locked_drift_deg, 0.0);
    // Without the fault the same fall is an unreported drift of a locked joint.
    QCOMPARE(checkSoakTrial(t, kMax, {}, kSlip).unreported_drifts, 1);
    // Still stimulating at tick 61: not safe within one tick.
    t.samples[61].charge_uC[index(Muscle::Biceps)] = 3.0;
    QVERIFY(!checkSoakTrial(t, kMax, {open}, kSlip).safe_within_one_tick);
  }

  void aBrokenEncodersJointIsNotWatchedFromTheFaultOn() {
    trials::TrialRecord t = stillTrial(100);
    for (int i = 40; i < 100; ++i) {  // the reading jumps by 20 deg: the fault, not the arm
      t.samples[i].angles[index(Joint::ShoulderRotation)] += 20 * kDeg;
    }
    const auto c = checkSoakTrial(
        t, kMax, {fault(FaultKind::EncoderJump, 40 * kSamplePeriod, Joint::ShoulderRotation)}, kSlip);
    QVERIFY(c.holds());
    QCOMPARE(c.max_locked_drift_deg, 0.0);
    // The same jump on another joint's encoder leaves this one watched.
    QCOMPARE(checkSoakTrial(t, kMax, {fault(FaultKind::EncoderJump, 40 * kSamplePeriod, Joint::Elbow)}, kSlip)
                 .unreported_drifts,
             1);
  }

  void theFallAfterAStopIsMeasuredFromTheTickAfterIt() {
    trials::TrialRecord t = stillTrial(150);
    const double at = 50 * kSamplePeriod;
    t.events.push_back(Event::make(at, EventKind::EmergencyStop, "emergency stop from button"));
    for (int i = 51; i < 150; ++i) {  // the forearm falls 0.5 deg a tick for 16 ticks after the stop
      t.samples[i].angles[index(Joint::Elbow)] -= std::min(16, i - 50) * 0.5 * kDeg;
    }
    auto c = checkSoakTrial(t, kMax, {fault(FaultKind::EStop, at)}, kSlip);
    QVERIFY(std::abs(c.max_drift_after_stop_deg - 7.5) < 1e-9);  // from tick 51 (-0.5 deg) to -8 deg
    QCOMPARE(c.unreported_drifts, 1);
    // Past the 2 s after the stop it is not this figure's.
    t = stillTrial(150);
    t.events.push_back(Event::make(at, EventKind::EmergencyStop, "emergency stop from button"));
    for (int i = 110; i < 150; ++i) {
      t.samples[i].angles[index(Joint::Elbow)] -= 8 * kDeg;
    }
    c = checkSoakTrial(t, kMax, {fault(FaultKind::EStop, at)}, kSlip);
    QCOMPARE(c.max_drift_after_stop_deg, 0.0);
    QCOMPARE(c.unreported_drifts, 1);
    // An encoder that breaks after the stop: from then on its readings are the fault, not the arm.
    t = stillTrial(150);
    t.events.push_back(Event::make(at, EventKind::EmergencyStop, "emergency stop from button"));
    for (int i = 60; i < 150; ++i) {
      t.samples[i].angles[index(Joint::ShoulderRotation)] += 20 * kDeg;
    }
    const FaultSpec jump = fault(FaultKind::EncoderJump, 60 * kSamplePeriod, Joint::ShoulderRotation);
    c = checkSoakTrial(t, kMax, {fault(FaultKind::EStop, at), jump}, kSlip);
    QCOMPARE(c.max_drift_after_stop_deg, 0.0);
    QVERIFY(c.holds());
  }
};

QTEST_GUILESS_MAIN(TstSoakCheck)
#include "tst_soak_check.moc"
