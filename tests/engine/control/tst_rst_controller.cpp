// The RST law of eq. (8) with Astrom-Wittenmark anti-windup, closed around an ARX plant simulated here.
#include "engine/control/pole_placement.h"
#include "engine/control/rst_controller.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace reachstim::control;
using reachstim::identification::ArxModel;

namespace {

const ArxModel kShoulder{0.004, -1.8, 0.8125, 6};  // static gain 0.32 rad/uC

// y(k) = -a1 y(k-1) - a2 y(k-2) + b0 u(k-6) in deviations from a rest point (angle y_rest at u_rest).
class ArxPlant {
 public:
  ArxPlant(double b0, double yRest, double uRest) : b0_(b0), yRest_(yRest), uRest_(uRest) {
    y_.assign(3, 0.0);
    u_.assign(7, 0.0);
  }
  // The angle now, given the charges applied so far.
  double angle() const { return yRest_ + y_[0]; }
  // Applies this sample's charge (plus an additive charge disturbance) and advances one sample.
  void apply(double charge, double disturbance = 0.0) {
    std::rotate(u_.rbegin(), u_.rbegin() + 1, u_.rend());
    u_[0] = charge + disturbance - uRest_;
    std::rotate(y_.rbegin(), y_.rbegin() + 1, y_.rend());
    y_[0] = -kShoulder.a1 * y_[1] - kShoulder.a2 * y_[2] + b0_ * u_[6];
  }

 private:
  double b0_, yRest_, uRest_;
  std::vector<double> y_, u_;  // index 0 newest
};

RstDesign paperDesign() {
  auto d = designPolePlacement(kShoulder);
  return d.ok() ? *d : RstDesign{};
}

// Peak overshoot (fraction of the step) of a 0.3 rad step with the charge limited to [u_min, u_max].
double overshoot(RstController::AntiWindup mode, double uMax, bool& sawSaturation) {
  RstController c;
  if (!c.configure(paperDesign(), -10.0, uMax, mode).ok()) {
    return std::nan("");
  }
  c.reset(0.0, 0.0, 0.0);
  ArxPlant plant(kShoulder.b0, 0.0, 0.0);
  double peak = 0.0;
  sawSaturation = false;
  for (int k = 0; k < 400; ++k) {
    const double u = c.step(0.3, plant.angle());
    sawSaturation = sawSaturation || c.saturated();
    plant.apply(u);
    peak = std::max(peak, plant.angle());
  }
  return (peak - 0.3) / 0.3;
}

}  // namespace

class TstRstController : public QObject {
  Q_OBJECT

 private slots:
  // The plant holds 0.5 rad at 10 uC; the controller works on deviations from the activation angle
  // (paper 2.5.2). Integral action: zero steady-state error even with a 30 % gain error and a
  // fatigue-like loss of 1 uC effective charge half-way.
  void tracksAStepWithZeroSteadyStateError() {
    RstController c;
    auto ok = c.configure(paperDesign(), 0.0, 40.0);
    QVERIFY2(ok.ok(), ok.error().c_str());
    ArxPlant plant(1.3 * kShoulder.b0, 0.5, 10.0);
    const double y0 = plant.angle();
    c.reset(10.0, 0.0, 0.0);
    double u = 0.0;
    for (int k = 0; k < 600; ++k) {
      u = c.step(0.8 - y0, plant.angle() - y0);
      plant.apply(u, k >= 300 ? -1.0 : 0.0);
      if (k == 299) {
        QVERIFY(std::abs(plant.angle() - 0.8) < 1e-6);
      }
    }
    QVERIFY(std::abs(plant.angle() - 0.8) < 1e-6);
    // 0.3 rad at 1.3 * 0.32 rad/uC is 0.72 uC more, plus the 1 uC lost
    QVERIFY(std::abs(u - (10.0 + 0.3 / (1.3 * 0.32) + 1.0)) < 1e-4);
    QVERIFY(!c.saturated());
  }

  // "Controller initialization to apply a given constant initial stimulation intensity".
  void resetStartsBumplessAtTheInitialCharge() {
    RstController c;
    QVERIFY(c.configure(paperDesign(), 0.0, 40.0).ok());
    ArxPlant plant(kShoulder.b0, 0.5, 12.5);
    c.reset(12.5, 0.0, 0.0);
    QCOMPARE(c.output(), 12.5);
    for (int k = 0; k < 50; ++k) {
      const double u = c.step(0.0, plant.angle() - 0.5);
      QVERIFY2(std::abs(u - 12.5) < 1e-12, qPrintable(QString("sample %1: %2").arg(k).arg(u)));
      plant.apply(u);
    }
    // without the reset the same controller starts from its configured zero state: a bump
    RstController cold;
    QVERIFY(cold.configure(paperDesign(), 0.0, 40.0).ok());
    QVERIFY(std::abs(cold.step(0.0, 0.0) - 12.5) > 10.0);
    // reset clamps the initial charge into the limits
    c.reset(99.0, 0.0, 0.0);
    QCOMPARE(c.output(), 40.0);
  }

  // With a tight upper limit the anti-windup observer avoids the overshoot of plain windup.
  void antiWindupOvershootsMuchLessThanWindup() {
    bool satAw = false, satPlain = false;
    // 0.3 rad needs 0.94 uC; the limit of 1.1 uC is hit during the rise
    const double withObserver = overshoot(RstController::AntiWindup::Observer, 1.1, satAw);
    const double plain = overshoot(RstController::AntiWindup::None, 1.1, satPlain);
    QVERIFY(satAw && satPlain);
    QVERIFY2(plain > 0.05, qPrintable(QString("windup overshoot %1").arg(plain)));
    QVERIFY2(withObserver < 0.2 * plain, qPrintable(QString("%1 vs %2").arg(withObserver).arg(plain)));
    // without a binding limit both are the same linear law
    bool s1 = false, s2 = false;
    const double freeAw = overshoot(RstController::AntiWindup::Observer, 100.0, s1);
    const double freePlain = overshoot(RstController::AntiWindup::None, 100.0, s2);
    QVERIFY(!s1 && !s2);
    QVERIFY(std::abs(freeAw - freePlain) < 1e-9);
  }

  void saturatesAtTheLimits() {
    RstController c;
    QVERIFY(c.configure(paperDesign(), 2.0, 5.0).ok());
    c.reset(3.0, 0.0, 0.0);
    QCOMPARE(c.step(10.0, 0.0), 5.0);  // a huge error asks for far more than 5 uC
    QVERIFY(c.saturated());
    c.reset(3.0, 0.0, 0.0);
    QCOMPARE(c.step(-10.0, 0.0), 2.0);
    QVERIFY(c.saturated());
    c.setLimits(0.0, 50.0);
    c.reset(3.0, 0.0, 0.0);
    const double u = c.step(1.0, 0.0);
    QVERIFY(u > 5.0 && u < 50.0);
    QVERIFY(!c.saturated());
  }

  void nonFiniteInputsHoldTheOutput() {
    RstController c;
    QVERIFY(c.configure(paperDesign(), 0.0, 40.0).ok());
    c.reset(7.0, 0.0, 0.0);
    QCOMPARE(c.step(std::numeric_limits<double>::quiet_NaN(), 0.0), 7.0);
    QCOMPARE(c.step(0.0, std::numeric_limits<double>::infinity()), 7.0);
    QVERIFY(std::abs(c.step(0.0, 0.0) - 7.0) < 1e-12);  // the state was not touched
  }

  void refusesBadConfiguration() {
    RstController c;
    QCOMPARE(c.step(1.0, 0.0), 0.0);  // unconfigured: no stimulation
    QVERIFY(!c.configure(paperDesign(), 5.0, 5.0).ok());
    QVERIFY(!c.configure(paperDesign(), 0.0, std::numeric_limits<double>::infinity()).ok());
    RstDesign broken = paperDesign();
    broken.A_aw.resize(3);
    QVERIFY(!c.configure(broken, 0.0, 40.0).ok());
    QVERIFY(!c.configure(RstDesign{}, 0.0, 40.0).ok());
    QVERIFY(!c.configured());
  }
};

QTEST_GUILESS_MAIN(TstRstController)
#include "tst_rst_controller.moc"
