// The reference path of paper section 2.5.3.
#include "engine/control/cosine_reference.h"

#include <QtTest>

#include <cmath>

using reachstim::control::CosineReference;

class TstCosineReference : public QObject {
  Q_OBJECT

 private slots:
  void defaultsAreThePrintedSampleCounts() {
    const CosineReference r;
    QCOMPARE(r.holdSamples(), 69);
    QCOMPARE(r.transitionSamples(), 150);
    QCOMPARE(r.endSample(), 219L);
  }

  void holdsThenRisesAlongHalfACosineToTheTarget() {
    const CosineReference r(69, 150);
    const double y0 = 0.2, target = 1.0;
    QCOMPARE(r.at(0, y0, target), y0);
    QCOMPARE(r.at(68, y0, target), y0);
    QCOMPARE(r.at(69, y0, target), y0);  // the cosine starts at its bottom
    QVERIFY(r.at(70, y0, target) > y0);
    QVERIFY(std::abs(r.at(69 + 75, y0, target) - 0.6) < 1e-12);  // midpoint: half-way
    // a quarter of the way: 0.5 (1 - cos(pi / 4)) of the span
    QVERIFY(std::abs(r.at(69 + 37, y0, target) - (y0 + 0.8 * 0.5 * (1.0 - std::cos(M_PI * 37.0 / 150.0)))) <
            1e-12);
    QVERIFY(r.at(219, y0, target) == target);  // reached exactly at N1 + N (QCOMPARE allows 1e-12 off)
    QCOMPARE(r.at(5000, y0, target), target);
    QCOMPARE(r.at(-3, y0, target), y0);
  }

  void isMonotoneAndSmooth() {
    const CosineReference r(10, 40);
    for (double target : {1.3, -0.7}) {
      double previous = r.at(0, 0.1, target);
      double largestStep = 0.0;
      for (long k = 1; k <= 60; ++k) {
        const double now = r.at(k, 0.1, target);
        QVERIFY((target > 0.1) ? now >= previous : now <= previous);
        largestStep = std::max(largestStep, std::abs(now - previous));
        previous = now;
      }
      // the steepest sample step of half a cosine is pi / 2 * span / N (about 1.57 / N of the span)
      QVERIFY(largestStep <= M_PI / 2.0 * std::abs(target - 0.1) / 40.0 + 1e-12);
      QVERIFY(largestStep > 1.5 * std::abs(target - 0.1) / 40.0);
    }
  }

  void degenerateParametersAreClamped() {
    const CosineReference r(-5, 0);  // N1 -> 0, N -> 1
    QCOMPARE(r.holdSamples(), 0);
    QCOMPARE(r.transitionSamples(), 1);
    QCOMPARE(r.at(0, 0.0, 1.0), 0.0);
    QCOMPARE(r.at(1, 0.0, 1.0), 1.0);
  }
};

QTEST_GUILESS_MAIN(TstCosineReference)
#include "tst_cosine_reference.moc"
