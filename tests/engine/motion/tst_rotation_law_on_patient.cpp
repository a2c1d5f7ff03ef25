// The shoulder horizontal rotation law of paper 2.5.4 (sign integral, with the velocity lead of
// MotionConfig as SequentialMover::configure sets it) on the virtual patient (S1, S3), the other two brakes
// locked: it must end by the |error| < 1 deg rule for a reachable target and by saturation against the
// exoskeleton's stop.
#include "engine/motion/rotation_law.h"
#include "tests/engine/motion/law_on_patient.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::ActivationRun;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::deg;
using reachstim::motion_test::LawSubjects;
using reachstim::motion_test::metTheErrorRule;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runActivation;
using reachstim::motion_test::stim;

namespace {

// The shipped rotation law (c_r = 0.1 uC/sample, 40 ms lead, 0.5 deg lock band, the approach speed bound)
// on its own misses the 1.5 deg accuracy rule from a standing start at zero charge: the deltoid's delayed
// torque slides the joint on through the 2.5 Nm brake after the lock. Measured on these four rows: 3.58 /
// 3.28 deg (S1 inward / outward) and 3.36 / 3.55 deg (S3) 1 s after the lock (before the speed bound, 80 ms
// lead: 3.70 / 3.26 and 2.96 / 3.41). In the drinking task (learned starts) the slide is 0.2 deg median,
// 1.1 deg p95. The sequential mover's settle watch and slip correction bring it back (tst_sequential_mover);
// this bound fails if the law itself gets worse.
constexpr double kRotationAfterLockBound_deg = 4.0;

void configureRotation(RotationLaw& law, const CalibratedSubject& s, const MotionConfig& config) {
  law.configure(config.rotation_slope_uC, stim(s, Muscle::DeltoidAnterior).max_uC,
                stim(s, Muscle::DeltoidPosterior).max_uC, config.rotation_learned_ramp_s,
                approachSpeedBound(config.rotation_speed_limit_rad_s, config));
}

}  // namespace

class TstRotationLawOnPatient : public QObject {
  Q_OBJECT
  LawSubjects subjects_;

 private slots:
  void initTestCase() {
    QByteArray failed;
    QVERIFY2(subjects_.calibrateAll(&failed), failed.constData());
  }

  void rotationReachesTargetsTwentyDegreesAway_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("toDeg");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s inward 10->30", s) << QByteArray(s) << 10.0 << 30.0;
      QTest::addRow("%s outward 20->0", s) << QByteArray(s) << 20.0 << 0.0;
    }
  }
  void rotationReachesTargetsTwentyDegreesAway() {
    QFETCH(QByteArray, name);
    QFETCH(double, fromDeg);
    QFETCH(double, toDeg);
    auto& s = subjects_[name];
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    RotationLaw law;
    configureRotation(law, s, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets them
    activation.setLockBand(config.rotation_lock_band_rad);
    placeAt(p, {45 * kDeg, fromDeg * kDeg, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderRotation, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(metTheErrorRule(run, toDeg * kDeg, config.rotation_lead_s, config.rotation_lock_band_rad),
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    // u_r(0) = 0 and no ramp: the brake is released on the first tick, the charge moves c_r per sample.
    QCOMPARE(run.ticks[0].phase, JointPhase::Active);
    QVERIFY(std::abs(std::abs(run.ticks[0].signal) - config.rotation_slope_uC) < 1e-12);
    for (std::size_t i = 1; i < run.ticks.size(); ++i) {
      if (run.ticks[i].phase == JointPhase::Active) {
        QVERIFY(std::abs(run.ticks[i].signal - run.ticks[i - 1].signal) <= config.rotation_slope_uC + 1e-12);
      }
    }
    // The shipped law's accuracy after the lock: where the rotation is 1 s after its brake locked.
    const double afterLock = std::abs(deg(run.trueAfterHold) - toDeg);
    qInfo("%s %.0f->%.0f: %.2f deg off 1 s after the lock", name.constData(), fromDeg, toDeg, afterLock);
    QVERIFY2(afterLock < kRotationAfterLockBound_deg,
             qPrintable(QString("%1 deg 1 s after locking").arg(deg(run.trueAfterHold))));
  }

  void rotationAgainstItsRangeSaturates_data() { LawSubjects::addRows(); }
  void rotationAgainstItsRangeSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    RotationLaw law;
    configureRotation(law, s, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets them
    activation.setLockBand(config.rotation_lock_band_rad);
    // 100 deg inward is beyond the exoskeleton's 95 deg stop and what the anterior deltoid can hold.
    placeAt(p, {45 * kDeg, 80 * kDeg, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderRotation, 100 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, stim(s, Muscle::DeltoidAnterior).max_uC);
    QVERIFY(deg(run.measuredAtEnd) < 96.0);
  }
};

QTEST_GUILESS_MAIN(TstRotationLawOnPatient)
#include "tst_rotation_law_on_patient.moc"
