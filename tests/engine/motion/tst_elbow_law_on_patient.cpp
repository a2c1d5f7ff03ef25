// The elbow law of paper 2.5.5 (sign integral, with the velocity lead of MotionConfig as
// SequentialMover::configure sets it) on the virtual patient (S1, S3), the other two brakes locked: it must
// end by the |error| < 1 deg rule for a reachable target, by saturation against the joint stop and by the
// 15 s time-out when the law is too slow, hold the forearm on its first activation and on the activations
// after a lock, and store its final intensity for the next activation's ramp.
#include "engine/motion/elbow_law.h"
#include "tests/engine/motion/law_on_patient.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::ActivationRun;
using reachstim::motion_test::deg;
using reachstim::motion_test::LawSubjects;
using reachstim::motion_test::maxFrom;
using reachstim::motion_test::metTheErrorRule;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runActivation;
using reachstim::motion_test::stim;

namespace {
// The shipped elbow law (c_e = 0.04 uC/sample, 40 ms lead, 0.5 deg lock band, the approach speed bound) on
// its own meets the 1.5 deg accuracy rule on these flexions: measured 0.44 / 0.18 deg (S1 60->80 / 90->110)
// and 1.05 / 0.25 deg (S3) 1 s after the lock. Without the speed bound (80 ms lead, 1 deg band) the forearm
// still moved when the brake locked and slid on through the 1.5 Nm brake: 7.85 / 5.28 and 8.19 / 4.33 deg.
constexpr double kElbowAfterLockBound_deg = 1.5;

using reachstim::motion_test::CalibratedSubject;

// The elbow law and its activation on a fresh patient of one subject, set up as SequentialMover::configure
// does (lead time, lock band), the law's last intensity `last_uC`.
struct ElbowBench {
  ElbowBench(const CalibratedSubject& s, const MotionConfig& c, double last_uC)
      : patient(motion_test::freshPatient(s)), config(c) {
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    law.setLastIntensity(last_uC);
    activation.setLeadTime(config.elbow_lead_s);
    activation.setLockBand(config.elbow_lock_band_rad);
  }
  std::unique_ptr<sim::VirtualPatient> patient;
  MotionConfig config;
  ElbowLaw law;
  JointActivation activation{law, config};
};

// The trial set-up's stand-in for the first activation's "last intensity": the middle of the biceps range.
double standIn(const CalibratedSubject& s) {
  return 0.5 * (stim(s, Muscle::Biceps).threshold_uC + stim(s, Muscle::Biceps).max_uC);
}
}  // namespace

class TstElbowLawOnPatient : public QObject {
  Q_OBJECT
  LawSubjects subjects_;

 private slots:
  void initTestCase() {
    QByteArray failed;
    QVERIFY2(subjects_.calibrateAll(&failed), failed.constData());
  }

  void elbowReachesTargetsTwentyDegreesAway_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("toDeg");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s flex 60->80", s) << QByteArray(s) << 60.0 << 80.0;
      QTest::addRow("%s flex 90->110", s) << QByteArray(s) << 90.0 << 110.0;
    }
  }
  void elbowReachesTargetsTwentyDegreesAway() {
    QFETCH(QByteArray, name);
    QFETCH(double, fromDeg);
    QFETCH(double, toDeg);
    auto& s = subjects_[name];
    ElbowBench bench(s, MotionConfig{}, 0.0);
    QVERIFY(bench.patient);
    const MotionConfig& config = bench.config;
    placeAt(*bench.patient, {30 * kDeg, 0.2, fromDeg * kDeg});
    const ActivationRun run = runActivation(*bench.patient, bench.activation, Joint::Elbow, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(metTheErrorRule(run, toDeg * kDeg, config.elbow_lead_s, config.elbow_lock_band_rad),
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    for (const JointTick& t : run.ticks) {
      QVERIFY(t.signal >= 0.0 && t.signal <= stim(s, Muscle::Biceps).max_uC + 1e-9);
    }
    // The shipped law's accuracy after the lock: where the forearm is 1 s after its brake locked.
    const double afterLock = std::abs(deg(run.trueAfterHold) - toDeg);
    qInfo("%s %.0f->%.0f: %.2f deg off 1 s after the lock", name.constData(), fromDeg, toDeg, afterLock);
    QVERIFY2(afterLock < kElbowAfterLockBound_deg,
             qPrintable(QString("%1 deg 1 s after locking").arg(deg(run.trueAfterHold))));
  }

  // The first elbow activation of a session has no previous intensity; the middle of the calibrated
  // biceps range stands in for it (as the trial set-up passes it on), and the law ramps to that.
  // The forearm must not fall while the biceps charge builds up.
  void elbowFirstActivationHoldsTheForearm_data() { LawSubjects::addRows(); }
  void elbowFirstActivationHoldsTheForearm() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    ElbowBench bench(s, MotionConfig{}, standIn(s));
    QVERIFY(bench.patient);
    placeAt(*bench.patient, {30 * kDeg, 0.2, 60 * kDeg});
    const ActivationRun run = runActivation(*bench.patient, bench.activation, Joint::Elbow, 80 * kDeg);
    QVERIFY(run.end != JointEnd::None);
    const double lowest = deg(*std::min_element(run.truth.begin(), run.truth.end()));
    QVERIFY2(lowest > 55.0, qPrintable(QString("the forearm fell to %1 deg").arg(lowest)));
  }

  // Ours ramps to the whole charge the last activation ended with, the paper's controller to half of it.
  void elbowStoresItsFinalIntensityAndRampsToIt_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<bool>("paper");
    QTest::addColumn<double>("start");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s reachstim", s) << QByteArray(s) << false << 4.0;
      QTest::addRow("%s paper", s) << QByteArray(s) << true << 2.0;
    }
  }
  void elbowStoresItsFinalIntensityAndRampsToIt() {
    QFETCH(QByteArray, name);
    QFETCH(bool, paper);
    QFETCH(double, start);
    auto& s = subjects_[name];
    ElbowBench bench(s, motionConfigFor(paper ? Controller::Paper : Controller::ReachStim), 4.0);
    QVERIFY(bench.patient);
    const MotionConfig& config = bench.config;
    const ElbowLaw& law = bench.law;
    placeAt(*bench.patient, {30 * kDeg, 0.2, 100 * kDeg});
    const ActivationRun run = runActivation(*bench.patient, bench.activation, Joint::Elbow, 120 * kDeg);
    QVERIFY(run.end != JointEnd::None && run.end != JointEnd::Aborted);
    // 1 s ramp to the start (4 or 2 uC), brake locked; the integrator starts there.
    int ramp = 0;
    for (const JointTick& t : run.ticks) {
      if (t.phase == JointPhase::RampUp) {
        ++ramp;
        QVERIFY(t.brake_locked);
        QVERIFY(std::abs(t.signal - start * ramp / 25) < 1e-12);
      }
    }
    QCOMPARE(ramp, 25);
    QVERIFY(std::abs(run.ticks[25].signal - start) <= config.elbow_slope_uC + 1e-12);
    // The final intensity is stored, and the next ramp goes to the same share of it.
    QCOMPARE(law.lastIntensity(), run.lastSignal);
    QVERIFY(std::abs(law.rampTarget() - start / 4.0 * run.lastSignal) < 1e-12);
    QCOMPARE(law.rampDuration(), run.lastSignal > 0.0 ? 1.0 : 0.0);
  }

  // The S5 / S3 trial's worst stop (docs/SAFETY.md "The arm never falls"): the forearm locked high after a
  // flexion, then a small flexion further up (the retract's first elbow activation). Ramped to 50 % of the
  // charge it was locked with (2.5.5), the biceps was below its threshold when the brake released and the
  // forearm fell at 60 deg/s (here: 36 deg down at 58 deg/s on S1), and a stop in that fall slid it 5.2 deg
  // through the brake. Ramped to the full charge (MotionConfig::elbow_ramp_fraction) it does not fall; and
  // the extension back down starts with the biceps carrying the forearm, which then sinks at 39 deg/s at
  // most on S1 and S3 (64-67 deg/s from half the charge).
  void elbowAfterALockDoesNotDropTheForearm_data() { LawSubjects::addRows(); }
  void elbowAfterALockDoesNotDropTheForearm() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    ElbowBench bench(s, MotionConfig{}, standIn(s));
    QVERIFY(bench.patient);
    auto& p = *bench.patient;
    JointActivation& activation = bench.activation;
    placeAt(p, {17 * kDeg, -10 * kDeg, 106 * kDeg});
    QCOMPARE(runActivation(p, activation, Joint::Elbow, 126 * kDeg).end, JointEnd::Reached);
    const auto fastestFall = [](const ActivationRun& run) {
      double fastest = 0.0;
      for (std::size_t i = 1; i < run.truth.size(); ++i) {
        fastest = std::max(fastest, (run.truth[i - 1] - run.truth[i]) / kSamplePeriod);
      }
      return deg(fastest);
    };
    const double locked = deg(p.trueAngles()[index(Joint::Elbow)]);
    const ActivationRun up = runActivation(p, activation, Joint::Elbow, (locked + 4.0) * kDeg);
    const double lowest = deg(*std::min_element(up.truth.begin(), up.truth.end()));
    const ActivationRun down = runActivation(p, activation, Joint::Elbow, 106 * kDeg);
    qInfo("%s: locked at %.2f deg; the flexion went down to %.2f deg, the extension sank at up to %.1f deg/s",
          name.constData(), locked, lowest, fastestFall(down));
    QCOMPARE(up.end, JointEnd::Reached);
    QVERIFY2(lowest > locked - 1.0, qPrintable(QString("the forearm fell to %1 deg").arg(lowest)));
    QCOMPARE(down.end, JointEnd::Reached);
    QVERIFY2(fastestFall(down) < 45.0, qPrintable(QString("%1 deg/s").arg(fastestFall(down))));
  }

  void elbowAgainstTheJointStopSaturates_data() { LawSubjects::addRows(); }
  void elbowAgainstTheJointStopSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    ElbowBench bench(s, MotionConfig{}, stim(s, Muscle::Biceps).max_uC);
    QVERIFY(bench.patient);
    const ElbowLaw& law = bench.law;
    // The exoskeleton's elbow stops at 152 deg; 160 deg cannot be reached however hard the biceps pulls.
    placeAt(*bench.patient, {30 * kDeg, 0.2, 140 * kDeg});
    const ActivationRun run = runActivation(*bench.patient, bench.activation, Joint::Elbow, 160 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, stim(s, Muscle::Biceps).max_uC);
    QVERIFY(deg(maxFrom(run.truth, 0)) < 153.0);
    QCOMPARE(law.lastIntensity(), stim(s, Muscle::Biceps).max_uC);
  }

  void elbowTooSlowTimesOut_data() { LawSubjects::addRows(); }
  void elbowTooSlowTimesOut() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    MotionConfig config;
    config.elbow_slope_uC = 0.0067;  // the paper's printed 6.7 nAs per sample, read literally
    ElbowBench bench(s, config, 0.0);
    QVERIFY(bench.patient);
    placeAt(*bench.patient, {30 * kDeg, 0.2, 60 * kDeg});
    const ActivationRun run = runActivation(*bench.patient, bench.activation, Joint::Elbow, 80 * kDeg);
    QCOMPARE(run.end, JointEnd::TimedOut);
    QCOMPARE(run.activeTicks, 376);  // > 15 s
    // It was still climbing: neither bound held the signal for 2 s.
    QVERIFY(run.lastSignal > 0.0 && run.lastSignal < stim(s, Muscle::Biceps).max_uC);
    QVERIFY(std::abs(run.lastSignal - 375 * 0.0067) < 0.05);
  }
};

QTEST_GUILESS_MAIN(TstElbowLawOnPatient)
#include "tst_elbow_law_on_patient.moc"
