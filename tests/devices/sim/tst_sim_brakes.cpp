// The exoskeleton's brakes (paper 2.2: 5 / 2.5 / 1.5 Nm): a locked joint holds any load below its
// holding torque without creeping, slips above it, medial-deltoid crosstalk can make the horizontal
// brake slip (paper section 4), the coils switch with their delays, and the released arm sinks slowly.
#include "sim_test_support.h"

#include <QtTest>

#include <algorithm>

#include <tuple>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

namespace {

const JointArray kPose{45 * kDeg, 10 * kDeg, 60 * kDeg};

// Locks everything at kPose, lets it settle, then adds an extra load on `joint` so that the total
// static load there is `total_Nm` (in the direction of the load already present). Returns the true
// angle drift of that joint over `seconds`.
double driftUnderLoad(const SubjectParams& s, Joint joint, double total_Nm, double seconds) {
  auto vp = makePatient(s);
  vp->setPose(kPose);
  vp->advance(1.0);
  const std::size_t j = index(joint);
  const double present = -vp->brakeTorque(joint);  // the static load the brake now carries
  const double direction = present >= 0.0 ? 1.0 : -1.0;
  FaultInjection load;
  load.extra_load_Nm[j] = direction * total_Nm - present;
  vp->setFaults(load);
  vp->advance(0.2);
  const double start = vp->trueAngles()[j];
  vp->advance(seconds);
  return std::abs(vp->trueAngles()[j] - start);
}

}  // namespace

class TstSimBrakes : public QObject {
  Q_OBJECT
 private slots:
  void holdsBelowHoldingTorqueWithoutCreep_data() {
    QTest::addColumn<QString>("subject");
    QTest::addColumn<int>("joint");
    for (const char* s : {"S1", "S5"}) {
      for (Joint j : kAllJoints) {
        QTest::addRow("%s %s", s, name(j).data()) << QString(s) << static_cast<int>(index(j));
      }
    }
  }
  void holdsBelowHoldingTorqueWithoutCreep() {
    QFETCH(QString, subject);
    QFETCH(int, joint);
    const SubjectParams s = preset(qPrintable(subject));
    const Joint j = static_cast<Joint>(joint);
    const double holding = s.brake_holding_Nm[index(j)];
    const double drift = driftUnderLoad(s, j, 0.95 * holding, 10.0);
    qInfo("%s %s: drift %.5f deg in 10 s at 95 %% of %.2f Nm", qPrintable(subject), name(j).data(),
          drift / kDeg, holding);
    QVERIFY2(drift < 0.1 * kDeg, qPrintable(QString("drift %1 deg").arg(drift / kDeg)));
  }

  void slipsAboveHoldingTorque_data() { holdsBelowHoldingTorqueWithoutCreep_data(); }
  void slipsAboveHoldingTorque() {
    QFETCH(QString, subject);
    QFETCH(int, joint);
    const SubjectParams s = preset(qPrintable(subject));
    const Joint j = static_cast<Joint>(joint);
    // Above holding + bearing friction (both resist a locked joint).
    const double total = 1.2 * s.brake_holding_Nm[index(j)] + s.bearing_friction_Nm[index(j)];
    const double drift = driftUnderLoad(s, j, total, 1.0);
    QVERIFY2(drift > 5 * kDeg, qPrintable(QString("drift %1 deg").arg(drift / kDeg)));
  }

  void medialDeltoidCrosstalkSlipsTheHorizontalBrake() {
    // S3: k_x = +0.40 (VIRTUAL_PATIENT.md cohort). At its comfort limit the medial deltoid makes
    // ~7.8 Nm, so ~3.1 Nm land on the 2.25 Nm (+0.3 Nm bearing) horizontal brake.
    const SubjectParams s = preset("S3");
    const double v_max = s.max_tolerated_uC[index(Muscle::DeltoidMedial)];
    auto vp = makePatient(s);
    QVERIFY(vp);
    vp->setPose({60 * kDeg, 0.0, 30 * kDeg});
    // The largest crosstalk while the contraction lasts: the arm also rises through its elevation brake,
    // and the torque-angle factor lowers the torque as it does.
    double crosstalk = 0.0;
    for (int k = 0; k < 75; ++k) {
      runTicks(*vp, only(Muscle::DeltoidMedial, v_max), kSamplePeriod);
      crosstalk = std::max(crosstalk, s.crosstalk_kx * vp->muscleTorque(Muscle::DeltoidMedial));
    }
    const double phi = vp->trueAngles()[index(Joint::ShoulderRotation)];
    qInfo("S3 at v_max: crosstalk %.2f Nm, phi_u slipped %.1f deg", crosstalk, phi / kDeg);
    QVERIFY(crosstalk > s.brake_holding_Nm[1] + s.bearing_friction_Nm[1]);
    QVERIFY2(phi > 2 * kDeg, qPrintable(QString::number(phi / kDeg)));  // k_x > 0: inward

    // Half-way up the recruitment range the same muscle stays below the brake: no slip.
    auto calm = makePatient(s);
    calm->setPose({60 * kDeg, 0.0, 30 * kDeg});
    const auto& dm = s.muscles[index(Muscle::DeltoidMedial)];
    const double half = 0.5 * (dm.recruitment_threshold_uC + dm.recruitment_saturation_uC);
    runTicks(*calm, only(Muscle::DeltoidMedial, half), 3.0);
    QVERIFY(s.crosstalk_kx * calm->muscleTorque(Muscle::DeltoidMedial) < 0.8 * s.brake_holding_Nm[1]);
    QVERIFY(std::abs(calm->trueAngles()[index(Joint::ShoulderRotation)]) < 0.1 * kDeg);
  }

  void jointLimitsStopTheArm() {
    // The MJCF ranges (-65..95 deg horizontal, 0..152 deg elbow) hold against a steady push.
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    vp->setPose({60 * kDeg, 0.0, 90 * kDeg});
    vp->setBrakes({true, false, false});
    FaultInjection push;
    push.extra_load_Nm = {0.0, 3.0, -3.0};
    vp->setFaults(push);
    vp->advance(4.0);
    const JointArray q = vp->trueAngles();
    QVERIFY2(q[1] > 90 * kDeg && q[1] < 96.5 * kDeg, qPrintable(QString::number(q[1] / kDeg)));
    QVERIFY2(q[2] > -1.5 * kDeg && q[2] < 1 * kDeg, qPrintable(QString::number(q[2] / kDeg)));
  }

  void coilsSwitchWithTheirDelays() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    const Joint e = Joint::ShoulderElevation;
    vp->setBrakes({false, false, false});
    vp->advance(0.028);
    QCOMPARE(vp->brakeHoldingFraction(e), 1.0);  // still holding inside the 45 ms release time
    vp->advance(0.024);
    QCOMPARE(vp->brakeHoldingFraction(e), 0.0);
    QVERIFY(!vp->read().brakes_locked[index(e)]);
    vp->setBrakes({true, true, true});
    vp->advance(0.012);
    QCOMPARE(vp->brakeHoldingFraction(e), 0.0);  // 30 ms engage time
    vp->advance(0.028);
    QCOMPARE(vp->brakeHoldingFraction(e), 1.0);
    QVERIFY(vp->read().brakes_locked[index(e)]);
  }

  void releasedArmSinksSlowlyUnderCompensation() {
    // Released at 60 deg without stimulation: how far it sank in 4 s and its top speed.
    const auto release = [](const SubjectParams& s, double& fastest) {
      auto vp = makePatient(s);
      vp->setPose({60 * kDeg, 0.0, 20 * kDeg});
      vp->setBrakes({false, true, true});
      fastest = 0.0;
      bool never_up = true;
      for (int k = 0; k < 100; ++k) {
        vp->advance(kSamplePeriod);
        fastest = std::max(fastest, -vp->trueVelocities()[0]);
        never_up = never_up && vp->trueVelocities()[0] <= 1e-6;
      }
      return std::tuple{60 * kDeg - vp->trueAngles()[0], never_up};
    };
    for (const SubjectParams& s : cohortS1toS5()) {
      double fastest = 0.0, unsupported = 0.0;
      const auto [sunk, never_up] = release(s, fastest);
      SubjectParams no_spring = s;
      no_spring.shoulder_compensation = 0.0;
      release(no_spring, unsupported);
      qInfo("%s: sank %.1f deg in 4 s, at most %.1f deg/s (%.0f deg/s without the spring)", s.name.c_str(),
            sunk / kDeg, fastest / kDeg, unsupported / kDeg);
      QVERIFY2(sunk > 20 * kDeg, qPrintable(QString::number(sunk / kDeg)));
      QVERIFY(never_up);  // the spring never pushes the arm up
      // Slowly: a fraction of the unsupported arm's speed, and well below a drop.
      QVERIFY2(fastest < 0.5 * unsupported, qPrintable(QString::number(fastest / kDeg)));
      QVERIFY2(fastest < 60 * kDeg, qPrintable(QString::number(fastest / kDeg)));
    }
  }
};

QTEST_GUILESS_MAIN(TstSimBrakes)
#include "tst_sim_brakes.moc"
