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

void configureRotation(RotationLaw& law, const CalibratedSubject& s, const MotionConfig& config) {
  law.configure(config.rotation_slope_uC, stim(s, Muscle::DeltoidAnterior).max_uC,
                stim(s, Muscle::DeltoidPosterior).max_uC);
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
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets it
    placeAt(p, {45 * kDeg, fromDeg * kDeg, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderRotation, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(metTheErrorRule(run, toDeg * kDeg, config.rotation_lead_s, config.tolerance_rad),
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    // u_r(0) = 0 and no ramp: the brake is released on the first tick, the charge moves 0.3 uC per sample.
    QCOMPARE(run.ticks[0].phase, JointPhase::Active);
    QVERIFY(std::abs(std::abs(run.ticks[0].signal) - config.rotation_slope_uC) < 1e-12);
    for (std::size_t i = 1; i < run.ticks.size(); ++i) {
      if (run.ticks[i].phase == JointPhase::Active) {
        QVERIFY(std::abs(run.ticks[i].signal - run.ticks[i - 1].signal) <= config.rotation_slope_uC + 1e-12);
      }
    }
    QEXPECT_FAIL(
        "",
        "BUG motion_config.h rotation_slope_uC = 0.3: the law crosses the 1 deg band at 40-60 deg/s "
        "with the deltoid near its maximum, the Locking tick holds that charge, and the joint slides "
        "10-20 deg past the target through the locked brake (the 40 ms lead of bbdca08 does not help)",
        Continue);
    QVERIFY2(std::abs(deg(run.trueAfterHold) - toDeg) < 1.5,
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
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets it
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
