// The saturated sign-integral laws of paper eqs. (13)-(16).
#include "engine/control/sign_integral.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim::control;

class TstSignIntegral : public QObject {
  Q_OBJECT

 private slots:
  void paperConstants() {
    QCOMPARE(kPaperRotationSlope_uC, 0.3);         // 0.3 uAs per sample
    QCOMPARE(kPaperElbowSlopePrinted_uC, 0.0067);  // the printed 6.7 nAs
  }

  void integratesTheSignOfTheError() {
    SignIntegralLaw law(0.5, 0.0, 10.0);
    law.reset(2.0);
    QCOMPARE(law.step(0.01), 2.5);  // only the sign matters
    QCOMPARE(law.step(100.0), 3.0);
    QCOMPARE(law.step(-0.2), 2.5);
    QCOMPARE(law.step(0.0), 2.5);  // sgn(0) = 0
    QCOMPARE(law.step(std::numeric_limits<double>::quiet_NaN()), 2.5);
    QCOMPARE(law.output(), 2.5);
    QVERIFY(!law.saturated());
  }

  void saturatesInsideTheIntegrator() {
    SignIntegralLaw law(0.3, -1.0, 1.0);
    law.reset(0.0);
    for (int k = 0; k < 20; ++k) {
      law.step(1.0);
    }
    QCOMPARE(law.output(), 1.0);
    QVERIFY(law.saturated());
    // no windup: the first opposite sign leaves the bound at once
    QVERIFY(std::abs(law.step(-1.0) - 0.7) < 1e-12);
    QVERIFY(!law.saturated());
    law.reset(5.0);  // clamped
    QCOMPARE(law.output(), 1.0);
    law.reset(-5.0);
    QCOMPARE(law.output(), -1.0);
    QCOMPARE(law.step(-1.0), -1.0);
    QVERIFY(law.saturated());
    SignIntegralLaw swapped(-0.3, 1.0, -1.0);  // bounds the other way round, slope magnitude
    QCOMPARE(swapped.lower(), -1.0);
    QCOMPARE(swapped.upper(), 1.0);
    QCOMPARE(swapped.slope(), 0.3);
  }

  void splitsTheRotationOntoTheTwoDeltoidHeads() {
    const RotationCharges inward = splitRotation(4.2);
    QCOMPARE(inward.anterior, 4.2);
    QCOMPARE(inward.posterior, 0.0);
    const RotationCharges outward = splitRotation(-3.1);
    QCOMPARE(outward.anterior, 0.0);
    QCOMPARE(outward.posterior, 3.1);
    const RotationCharges none = splitRotation(0.0);
    QCOMPARE(none.anterior, 0.0);
    QCOMPARE(none.posterior, 0.0);
    const RotationCharges nan = splitRotation(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(nan.anterior, 0.0);
    QCOMPARE(nan.posterior, 0.0);
  }

  void rotationLawOfSection254() {
    SignIntegralLaw law = rotationLaw(6.0, 9.0);  // vmax posterior 6, anterior 9
    QCOMPARE(law.lower(), -6.0);
    QCOMPARE(law.upper(), 9.0);
    QCOMPARE(law.slope(), 0.3);
    QCOMPARE(law.output(), 0.0);  // u_r(0) = 0
    for (int k = 0; k < 10; ++k) {
      law.step(-0.05);  // target at smaller phi_u: outward, posterior head
    }
    QVERIFY(std::abs(law.output() + 3.0) < 1e-12);
    QVERIFY(std::abs(splitRotation(law.output()).posterior - 3.0) < 1e-12);
    for (int k = 0; k < 100; ++k) {
      law.step(-0.05);
    }
    QCOMPARE(law.output(), -6.0);
    QVERIFY(law.saturated());
  }

  void elbowLawOfSection255() {
    SignIntegralLaw law = elbowLaw(12.0, 0.1, 4.0);
    QCOMPARE(law.lower(), 0.0);
    QCOMPARE(law.upper(), 12.0);
    QCOMPARE(law.output(), 4.0);  // v_b(0) = v_b,init
    QVERIFY(std::abs(law.step(0.2) - 4.1) < 1e-12);
    for (int k = 0; k < 100; ++k) {
      law.step(-0.2);  // forearm above target: less biceps, gravity lowers it
    }
    QCOMPARE(law.output(), 0.0);
    QVERIFY(law.saturated());
    QCOMPARE(elbowLaw(12.0, 0.1, 30.0).output(), 12.0);  // init clamped
  }
};

QTEST_GUILESS_MAIN(TstSignIntegral)
#include "tst_sign_integral.moc"
