// The phase machine every joint shares (paper Figure 6 and 2.5.2): ramp-up with the brake locked, brake
// release and closed-loop control, the three deactivation rules, one Locking tick, abort. Driven with a
// scripted JointLaw, so every expected number below is the script's, not the machine's.
#include "engine/motion/approach_speed.h"
#include "engine/motion/elbow_law.h"
#include "engine/motion/joint_activation.h"
#include "engine/motion/shoulder_law.h"

#include <QtTest>

#include <cmath>
#include <functional>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;

namespace {

constexpr double kDegree = M_PI / 180.0;

// A JointLaw whose every answer comes from the test: signal(k), saturated(k) and settled(k) for the k-th
// active sample (0-based), and a record of the calls the machine made.
class ScriptedLaw final : public JointLaw {
 public:
  double ramp_target = 10.0;
  double ramp_s = 0.4;  // 10 samples of 40 ms
  std::function<double(int)> signal = [](int k) { return 20.0 + k; };
  std::function<bool(int)> saturation = [](int) { return false; };
  std::function<bool(int)> settled = [](int) { return true; };
  double reference_value = 0.5;

  int activations = 0;
  double activated_y0 = std::nan("");
  double activated_target = std::nan("");
  int steps = 0;
  std::vector<double> finished;    // every finish(lastSignal)
  std::vector<double> velocities;  // the velocity every step() was given

  double rampTarget() const override { return ramp_target; }
  double rampDuration() const override { return ramp_s; }
  void activate(double y0, double target) override {
    ++activations;
    activated_y0 = y0;
    activated_target = target;
    k_ = -1;
  }
  double step(double, double velocity) override {
    ++steps;
    velocities.push_back(velocity);
    ++k_;
    return signal(k_);
  }
  double reference() const override { return reference_value; }
  bool referenceSettled() const override { return settled(k_); }
  bool saturated() const override { return saturation(k_); }
  void applyCharges(double u, MuscleArray& charges) const override { charges[0] = u; }
  void finish(double lastSignal) override { finished.push_back(lastSignal); }

 private:
  int k_ = -1;
};

// Runs until the activation leaves Active (or maxTicks), returning every tick. `measured(i)` is the
// angle given at tick i (0 = the first step after begin()).
std::vector<JointTick> run(JointActivation& activation, const std::function<double(int)>& measured,
                           int maxTicks = 2000) {
  std::vector<JointTick> ticks;
  for (int i = 0; i < maxTicks && activation.busy(); ++i) {
    ticks.push_back(activation.step(measured(i)));
  }
  return ticks;
}

int countPhase(const std::vector<JointTick>& ticks, JointPhase phase) {
  int n = 0;
  for (const auto& t : ticks) {
    n += t.phase == phase ? 1 : 0;
  }
  return n;
}

constexpr double kTarget = 0.8;
constexpr double kFar = 0.5;  // 17 deg from the target: the error rule never fires

}  // namespace

class TstJointActivation : public QObject {
  Q_OBJECT

 private slots:
  void rampUpIsLinearToTheRampTargetWithTheBrakeLocked() {
    ScriptedLaw law;
    law.ramp_target = 12.0;
    law.ramp_s = 0.4;  // 10 samples
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.30);
    QCOMPARE(activation.phase(), JointPhase::RampUp);
    QCOMPARE(law.activations, 0);  // the brake is not released before the ramp has ended
    for (int i = 1; i <= 10; ++i) {
      const JointTick t = activation.step(0.30 + 0.001 * i);
      QCOMPARE(t.phase, JointPhase::RampUp);
      QVERIFY(t.brake_locked);
      QVERIFY(std::isnan(t.reference));
      QVERIFY(std::abs(t.signal - 1.2 * i) < 1e-12);  // 12 uC in 10 equal steps
      QCOMPARE(law.steps, 0);
      QCOMPARE(law.activations, i == 10 ? 1 : 0);
    }
    // The law was activated with the angle of the last ramp tick and the target.
    QCOMPARE(law.activated_y0, 0.31);
    QCOMPARE(law.activated_target, kTarget);
    QCOMPARE(activation.phase(), JointPhase::Active);
    QCOMPARE(activation.activeSeconds(), 0.0);  // ramp samples do not count
    const JointTick first = activation.step(kFar);
    QCOMPARE(first.phase, JointPhase::Active);
    QVERIFY(!first.brake_locked);
    QCOMPARE(first.signal, 20.0);
    QCOMPARE(first.reference, 0.5);
  }

  void rampLengthFollowsTheLawsDuration_data() {
    QTest::addColumn<double>("seconds");
    QTest::addColumn<int>("samples");
    QTest::newRow("elbow 1 s") << 1.0 << 25;
    QTest::newRow("0.2 s") << 0.2 << 5;
    QTest::newRow("one sample") << 0.04 << 1;
  }
  void rampLengthFollowsTheLawsDuration() {
    QFETCH(double, seconds);
    QFETCH(int, samples);
    ScriptedLaw law;
    law.ramp_s = seconds;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(
        activation, [](int) { return kFar; }, samples + 3);
    QCOMPARE(countPhase(ticks, JointPhase::RampUp), samples);
    // The ramp ends exactly at its target (QCOMPARE would let a summed ramp 1e-12 short of it pass).
    QVERIFY(ticks[samples - 1].signal == law.ramp_target);
  }

  void noRampReleasesTheBrakeOnTheFirstTick() {
    ScriptedLaw law;
    law.ramp_s = 0.0;  // rotation (u_r(0) = 0) and an elbow with no stored intensity
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.25);
    QCOMPARE(law.activations, 1);
    QCOMPARE(law.activated_y0, 0.25);
    QCOMPARE(activation.phase(), JointPhase::Active);
    const JointTick t = activation.step(kFar);
    QCOMPARE(t.phase, JointPhase::Active);
    QVERIFY(!t.brake_locked);
  }

  void brakeIsReleasedOnlyWhileActive() {
    ScriptedLaw law;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    // 10 ramp samples, 30 active samples far from the target, then at the target: Reached.
    const auto ticks = run(activation, [](int i) { return i < 40 ? kFar : kTarget + 0.2 * kDegree; });
    QCOMPARE(int(ticks.size()), 10 + 31 + 1);
    int released = 0;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      const JointTick& t = ticks[i];
      const bool endingTick = i == 40;  // the Active sample that met the rule locks at once
      QCOMPARE(t.brake_locked, !(t.phase == JointPhase::Active && !endingTick));
      released += t.brake_locked ? 0 : 1;
    }
    QCOMPARE(released, 30);
    QCOMPARE(ticks.back().phase, JointPhase::Locking);
    QCOMPARE(activation.end(), JointEnd::Reached);
    const JointTick after = activation.step(kTarget);
    QCOMPARE(after.phase, JointPhase::Done);
    QVERIFY(after.brake_locked);
    QCOMPARE(after.signal, 0.0);
  }

  void reachedOnlyOnceTheReferenceIsSettled() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    law.settled = [](int k) { return k >= 20; };  // the cosine reference is still moving before that
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    // The arm sits within 0.5 deg of the target from the first sample on.
    const auto ticks = run(activation, [](int) { return kTarget - 0.5 * kDegree; });
    QCOMPARE(activation.end(), JointEnd::Reached);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 21);  // samples 0..20; settled first at sample 20
    QCOMPARE(activation.activeSeconds(), 21 * kSamplePeriod);
  }

  void errorRuleUsesTheOneDegreeBand_data() {
    QTest::addColumn<double>("errorDeg");
    QTest::addColumn<bool>("reached");
    QTest::newRow("0.9 deg below") << -0.9 << true;
    QTest::newRow("0.9 deg above") << 0.9 << true;
    QTest::newRow("1.1 deg below") << -1.1 << false;
    QTest::newRow("1.1 deg above") << 1.1 << false;
  }
  void errorRuleUsesTheOneDegreeBand() {
    QFETCH(double, errorDeg);
    QFETCH(bool, reached);
    ScriptedLaw law;
    law.ramp_s = 0.0;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const JointTick t = activation.step(kTarget + errorDeg * kDegree);
    QCOMPARE(t.brake_locked, reached);
    QCOMPARE(activation.end(), reached ? JointEnd::Reached : JointEnd::None);
    QCOMPARE(activation.phase(), reached ? JointPhase::Locking : JointPhase::Active);
  }

  // Beyond the paper (motion_config.h rotation_lead_s / elbow_lead_s): with a lead time the error rule
  // judges measured + velocity x lead, the velocity taken over the last three samples.
  void leadTimeLocksAJointThatWillReachTheBand_data() {
    QTest::addColumn<double>("lead");
    QTest::addColumn<int>("activeSamples");
    QTest::addColumn<double>("errorDegAtLock");
    // The joint approaches at 2 deg per sample (50 deg/s) from 20 deg below the target.
    QTest::newRow("paper rule") << 0.0 << 11 << 0.0;
    QTest::newRow("40 ms lead") << 0.04 << 10 << 2.0;  // 2 deg short, in the band 40 ms later
    QTest::newRow("80 ms lead") << 0.08 << 9 << 4.0;   // 4 deg short, 80 ms before
  }
  void leadTimeLocksAJointThatWillReachTheBand() {
    QFETCH(double, lead);
    QFETCH(int, activeSamples);
    QFETCH(double, errorDegAtLock);
    ScriptedLaw law;
    law.ramp_s = 0.0;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.setLeadTime(lead);
    activation.begin(kTarget, kTarget - 20 * kDegree);
    const auto at = [](int i) { return kTarget - 20 * kDegree + 2 * kDegree * i; };
    const auto ticks = run(activation, at, 40);
    QCOMPARE(activation.end(), JointEnd::Reached);
    QCOMPARE(countPhase(ticks, JointPhase::Active), activeSamples);
    QVERIFY(std::abs((kTarget - at(activeSamples - 1)) / kDegree - errorDegAtLock) < 1e-9);
  }

  void leadTimeLocksAJointThatWouldJumpOverTheBand() {
    // 5 deg per sample: from 1.5 deg short the next sample is 3.5 deg past; the paper rule never sees
    // the joint inside the 1 deg band, the lead sees it cross within 40 ms.
    const auto at = [](int i) { return kTarget - 21.5 * kDegree + 5 * kDegree * i; };
    for (double lead : {0.0, 0.04}) {
      ScriptedLaw law;
      law.ramp_s = 0.0;
      MotionConfig config;
      JointActivation activation(law, config);
      activation.setLeadTime(lead);
      activation.begin(kTarget, at(0));
      const auto ticks = run(activation, at, 12);
      if (lead > 0.0) {
        QCOMPARE(activation.end(), JointEnd::Reached);
        QCOMPARE(countPhase(ticks, JointPhase::Active), 5);  // locked at 1.5 deg short
      } else {
        QCOMPARE(activation.end(), JointEnd::None);  // still active after 12 samples, far past the target
        QCOMPARE(activation.phase(), JointPhase::Active);
      }
    }
  }

  void leadTimeWaitsForAVelocityAndASettledReference() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    law.settled = [](int k) { return k >= 8; };
    MotionConfig config;
    JointActivation activation(law, config);
    activation.setLeadTime(0.04);
    // 2 deg/sample, arriving 2 deg short of the target at sample 7: the lead would fire there, but the
    // reference is not settled until sample 8, where the joint is exactly 0 deg off.
    activation.begin(kTarget, kTarget - 16 * kDegree);
    const auto ticks = run(
        activation, [](int i) { return kTarget - 16 * kDegree + 2 * kDegree * i; }, 40);
    QCOMPARE(activation.end(), JointEnd::Reached);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 9);
    // No velocity before four samples: a joint starting 2 deg short and moving fast is not locked at once.
    ScriptedLaw fast;
    fast.ramp_s = 0.0;
    JointActivation early(fast, config);
    early.setLeadTime(0.04);
    early.begin(kTarget, kTarget - 2 * kDegree);
    const JointTick first = early.step(kTarget - 2 * kDegree);
    QCOMPARE(first.phase, JointPhase::Active);
    QVERIFY(!first.brake_locked);
  }

  void saturatedForMoreThanTwoSecondsEnds() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    law.saturation = [](int) { return true; };
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(activation, [](int) { return kFar; });
    QCOMPARE(activation.end(), JointEnd::Saturated);
    // 50 samples are exactly 2 s, which is not more than 2 s; the 51st ends it.
    QCOMPARE(countPhase(ticks, JointPhase::Active), 51);
    QCOMPARE(law.finished.size(), size_t(1));
    QCOMPARE(law.finished[0], 20.0 + 50);
  }

  void oneUnsaturatedSampleRestartsTheSaturationClock() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    law.saturation = [](int k) { return k != 50; };  // 50 saturated, one not, then saturated again
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(activation, [](int) { return kFar; });
    QCOMPARE(activation.end(), JointEnd::Saturated);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 50 + 1 + 51);
  }

  void activeForMoreThanFifteenSecondsTimesOut() {
    ScriptedLaw law;
    law.ramp_s = 1.0;                                    // the ramp does not count toward the 15 s
    law.saturation = [](int k) { return k % 40 < 30; };  // saturated in bursts of 1.2 s only
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(activation, [](int) { return kFar; });
    QCOMPARE(activation.end(), JointEnd::TimedOut);
    QCOMPARE(countPhase(ticks, JointPhase::RampUp), 25);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 376);  // 375 samples are exactly 15 s
    QVERIFY(std::abs(activation.activeSeconds() - 15.04) < 1e-9);
  }

  void configuredLimitsAreTheOnesUsed() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    law.saturation = [](int) { return true; };
    MotionConfig config;
    config.saturation_limit_s = 0.4;
    config.activation_timeout_s = 100.0;
    config.tolerance_rad = 3.0 * kDegree;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    auto ticks = run(activation, [](int) { return kFar; });
    QCOMPARE(activation.end(), JointEnd::Saturated);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 11);

    activation.begin(kTarget, 0.3);
    const JointTick t = activation.step(kTarget + 2.5 * kDegree);
    QVERIFY(t.brake_locked);
    QCOMPARE(activation.end(), JointEnd::Reached);
  }

  void lockingTickHoldsTheLastSignalThenZero() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(activation, [](int i) { return i < 7 ? kFar : kTarget; });
    QCOMPARE(int(ticks.size()), 8 + 1);
    const JointTick& ending = ticks[7];
    QCOMPARE(ending.phase, JointPhase::Active);
    QVERIFY(ending.brake_locked);
    QCOMPARE(ending.signal, 27.0);
    const JointTick& locking = ticks[8];
    QCOMPARE(locking.phase, JointPhase::Locking);
    QVERIFY(locking.brake_locked);
    QCOMPARE(locking.signal, 27.0);  // the charge keeps holding the arm while the brake engages
    QVERIFY(std::isnan(locking.reference));
    QCOMPARE(law.steps, 8);  // the law is not stepped in Locking
    QCOMPARE(law.finished, std::vector<double>{27.0});
    for (int i = 0; i < 3; ++i) {
      const JointTick done = activation.step(kTarget);
      QCOMPARE(done.phase, JointPhase::Done);
      QVERIFY(done.brake_locked);
      QCOMPARE(done.signal, 0.0);
    }
    QVERIFY(!activation.busy());
    QCOMPARE(law.finished.size(), size_t(1));
  }

  void abortFromEveryPhaseLocksAndZeroes_data() {
    QTest::addColumn<int>("ticksBeforeAbort");
    QTest::addColumn<int>("phase");
    QTest::addColumn<double>("lastFinished");  // NaN: finish() never called
    // 10 ramp samples; the target is met at tick 19 (active sample 9, signal 29), Locking at tick 20.
    QTest::newRow("idle") << -1 << int(JointPhase::Idle) << std::nan("");
    QTest::newRow("ramp-up") << 3 << int(JointPhase::RampUp) << std::nan("-");
    QTest::newRow("active") << 15 << int(JointPhase::Active) << 24.0;
    QTest::newRow("locking") << 20 << int(JointPhase::Locking) << 29.0;
    QTest::newRow("done") << 22 << int(JointPhase::Done) << 29.0;
  }
  void abortFromEveryPhaseLocksAndZeroes() {
    QFETCH(int, ticksBeforeAbort);
    QFETCH(int, phase);
    QFETCH(double, lastFinished);
    ScriptedLaw law;
    MotionConfig config;
    JointActivation activation(law, config);
    if (ticksBeforeAbort >= 0) {
      activation.begin(kTarget, 0.3);
      for (int i = 0; i < ticksBeforeAbort; ++i) {
        activation.step(i < 19 ? kFar : kTarget);
      }
    }
    QCOMPARE(int(activation.phase()), phase);
    const bool wasBusy = activation.busy();
    activation.abort();
    QVERIFY(!activation.busy());
    const JointEnd expectedEnd = wasBusy                          ? JointEnd::Aborted
                                 : phase == int(JointPhase::Done) ? JointEnd::Reached
                                                                  : JointEnd::None;
    QCOMPARE(activation.end(), expectedEnd);
    if (phase == int(JointPhase::Idle)) {
      QVERIFY(law.finished.empty());
    } else if (!std::isnan(lastFinished)) {
      QVERIFY(!law.finished.empty());
      QCOMPARE(law.finished.back(), lastFinished);  // what the next activation starts from
    }
    for (int i = 0; i < 3; ++i) {
      const JointTick t = activation.step(kFar);
      QVERIFY(t.brake_locked);
      QCOMPARE(t.signal, 0.0);
      QVERIFY(t.phase != JointPhase::Active && t.phase != JointPhase::RampUp);
    }
    QCOMPARE(law.steps, std::max(0, std::min(ticksBeforeAbort, 20) - 10));
  }

  void activeSecondsCountsOnlyActiveSamples() {
    ScriptedLaw law;
    law.ramp_s = 0.6;  // 15 ramp samples
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, 0.3);
    const auto ticks = run(activation, [](int i) { return i < 15 + 29 ? kFar : kTarget; });
    QCOMPARE(countPhase(ticks, JointPhase::RampUp), 15);
    QCOMPARE(countPhase(ticks, JointPhase::Active), 30);
    QCOMPARE(countPhase(ticks, JointPhase::Locking), 1);
    QVERIFY(std::abs(activation.activeSeconds() - 1.2) < 1e-12);
    for (int i = 0; i < 5; ++i) {
      activation.step(kTarget);  // Done ticks add nothing
    }
    QVERIFY(std::abs(activation.activeSeconds() - 1.2) < 1e-12);
    // A new activation counts from zero; an abort keeps what was active so far.
    activation.begin(kTarget, 0.3);
    QCOMPARE(activation.activeSeconds(), 0.0);
    QCOMPARE(activation.end(), JointEnd::None);
    for (int i = 0; i < 15 + 4; ++i) {
      activation.step(kFar);
    }
    activation.abort();
    QVERIFY(std::abs(activation.activeSeconds() - 4 * kSamplePeriod) < 1e-12);
  }

  // An activation aborted before its brake was ever released has not controlled anything: the intensity
  // the next activation ramps to must stay the one stored by the last completed activation (2.5.2:
  // "initialized to apply the intensity stored at the end of the previous activation"; 2.5.5 likewise).
  void abortDuringRampUpKeepsTheStoredIntensity() {
    MotionConfig config;
    control::RstDesign design;  // a minimal consistent design: R = 1 - q^-1, S = T = 0.1
    design.R = Eigen::Vector2d(1.0, -1.0);
    design.A_aw = Eigen::Vector2d(1.0, -0.5);
    design.S = Eigen::Vector2d(0.1, 0.0);
    design.T = Eigen::Vector2d(0.1, 0.0);
    ShoulderLaw shoulder;
    shoulder.configure(design, 5.0, 30.0, config);
    shoulder.setStoredIntensity(18.0);
    JointActivation shoulderActivation(shoulder, config);
    shoulderActivation.begin(kTarget, 0.3);
    for (int i = 0; i < 3; ++i) {
      shoulderActivation.step(0.3);  // 3 of 38 ramp samples: 1.4 uC
    }
    shoulderActivation.abort();
    QCOMPARE(shoulder.storedIntensity(), 18.0);

    ElbowLaw elbow;
    elbow.configure(20.0, config);
    elbow.setLastIntensity(12.0);
    JointActivation elbowActivation(elbow, config);
    elbowActivation.begin(kTarget, 0.3);
    elbowActivation.step(0.3);  // 1 of 25 ramp samples toward 12 uC (the whole last charge)
    elbowActivation.abort();
    QCOMPARE(elbow.lastIntensity(), 12.0);
  }

  // The law is given the joint's velocity over the last three samples (120 ms), 0 until there are four.
  void lawIsGivenTheVelocityOverTheLastThreeSamples() {
    ScriptedLaw law;
    law.ramp_s = 0.0;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.begin(kTarget, kTarget - 30 * kDegree);
    run(
        activation, [](int i) { return kTarget - 30 * kDegree + 2 * kDegree * i; }, 6);
    QCOMPARE(law.velocities.size(), std::size_t{6});
    for (std::size_t k = 0; k < 4; ++k) {
      QCOMPARE(law.velocities[k], 0.0);
    }
    for (std::size_t k = 4; k < 6; ++k) {
      QVERIFY(std::abs(law.velocities[k] - 2 * kDegree / kSamplePeriod) < 1e-9);  // 50 deg/s
    }
  }

  // Beyond the paper (motion_config.h *_lock_band_rad): the band the error rule locks in can be narrower
  // than the paper's 1 deg.
  void lockBandNarrowsTheErrorRule_data() {
    QTest::addColumn<double>("bandDeg");
    QTest::addColumn<double>("errorDeg");
    QTest::addColumn<bool>("reached");
    QTest::newRow("paper band, 0.8 deg") << 0.0 << 0.8 << true;
    QTest::newRow("0.5 deg band, 0.8 deg") << 0.5 << 0.8 << false;
    QTest::newRow("0.5 deg band, 0.4 deg") << 0.5 << 0.4 << true;
    QTest::newRow("0.5 deg band, 0.4 deg past") << 0.5 << -0.4 << true;
  }
  void lockBandNarrowsTheErrorRule() {
    QFETCH(double, bandDeg);
    QFETCH(double, errorDeg);
    QFETCH(bool, reached);
    ScriptedLaw law;
    law.ramp_s = 0.0;
    MotionConfig config;
    JointActivation activation(law, config);
    activation.setLockBand(bandDeg * kDegree);
    activation.begin(kTarget, kTarget - 10 * kDegree);
    const JointTick t = activation.step(kTarget - errorDeg * kDegree);  // no lead: a still joint
    QCOMPARE(t.brake_locked, reached);
  }

  // Beyond the paper (approach_speed.h): the sign integral follows the error while the joint moves toward
  // the target no faster than |error| / approach_s within [min, max], and eases off (the negated error)
  // while it moves faster; no bound (max 0) is the paper's law.
  void approachSpeedBoundEasesOffOnlyWhenTooFast_data() {
    QTest::addColumn<double>("errorDeg");
    QTest::addColumn<double>("velocityDegS");
    QTest::addColumn<bool>("easesOff");
    // max 25 deg/s, approach 0.4 s, min 6 deg/s: 20 deg away the allowed speed is 25 deg/s (50 clamped),
    // 4 deg away 10 deg/s, 1 deg away 6 deg/s (2.5 clamped).
    QTest::newRow("far, slow") << 20.0 << 24.0 << false;
    QTest::newRow("far, too fast") << 20.0 << 26.0 << true;
    QTest::newRow("4 deg, 9 deg/s") << 4.0 << 9.0 << false;
    QTest::newRow("4 deg, 11 deg/s") << 4.0 << 11.0 << true;
    QTest::newRow("1 deg, 5 deg/s") << 1.0 << 5.0 << false;
    QTest::newRow("1 deg, 7 deg/s") << 1.0 << 7.0 << true;
    QTest::newRow("negative error, too fast toward") << -4.0 << -11.0 << true;
    QTest::newRow("negative error, moving away fast") << -4.0 << 40.0 << false;
    QTest::newRow("moving away fast") << 4.0 << -40.0 << false;
  }
  void approachSpeedBoundEasesOffOnlyWhenTooFast() {
    QFETCH(double, errorDeg);
    QFETCH(double, velocityDegS);
    QFETCH(bool, easesOff);
    const ApproachSpeedBound bound{25 * kDegree, 0.4, 6 * kDegree};
    const double e = errorDeg * kDegree;
    QCOMPARE(bound.drive(e, velocityDegS * kDegree), easesOff ? -e : e);
    const ApproachSpeedBound none{};
    QCOMPARE(none.drive(e, velocityDegS * kDegree), e);
    QCOMPARE(bound.drive(e, std::nan("")), e);  // no velocity: the paper's law
  }
};

QTEST_GUILESS_MAIN(TstJointActivation)
#include "tst_joint_activation.moc"
