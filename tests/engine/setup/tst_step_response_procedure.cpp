// The shoulder step response of paper section 2.5.2 on a known ARX arm: ramp-in with the brake locked,
// a hold at v_low + 0.2 (v_high - v_low) until the arm is still, the step to v_low + 0.7 (v_high - v_low)
// with only the elevation brake released, the lowering ramp after it, the angle guard, stop, and the
// identification (best delay) and controller design from what was recorded.
#include "engine/setup/step_response_procedure.h"

#include <QtTest>

#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

using namespace reachstim;
using reachstim::identification::ArxModel;
using reachstim::setup::StepResponseConfig;
using reachstim::setup::StepResponseProcedure;

namespace {

using State = StepResponseProcedure::State;

constexpr std::size_t kElevation = index(Joint::ShoulderElevation);
constexpr std::size_t kDm = index(Muscle::DeltoidMedial);
// Onset 8 uC, maximum 12 uC: the step goes from 8.8 uC to 10.8 uC.
constexpr MuscleCalibration kMedialDeltoid{8.0, 12.0};

// Poles 0.9 +- 0.05 i, static gain 0.004 / 0.0125 = 0.32 rad/uC: the 2.0 uC step lifts the arm 0.64 rad.
constexpr ArxModel kShoulder{0.004, -1.8, 0.8125, 6};

// Eq. (7) as an arm: y(k) = rest + x(k), x(k) = -a1 x(k-1) - a2 x(k-2) + b0 (u(k-d) - u_rest). While the
// elevation brake is locked the arm stays put and the brake carries the muscle: it is released at rest
// at u_rest, the charge it was placed for.
class ArxArm {
 public:
  ArxArm(const ArxModel& m, double restAngle, double restCharge, double noise = 0.0, unsigned seed = 1)
      : m_(m),
        rest_(restAngle),
        uRest_(restCharge),
        inputs_(static_cast<std::size_t>(m.delay), restCharge),
        rng_(seed),
        noise_(0.0, noise > 0.0 ? noise : 1.0),
        sigma_(noise) {}

  SensorFrame read() {
    SensorFrame f;
    f.angles = {rest_ + x_[0] + (sigma_ > 0.0 ? noise_(rng_) : 0.0), 0.1, 1.2};
    f.angles_valid = true;
    return f;
  }
  void apply(const ActuatorCommand& c) {
    if (c.brakes_lock[kElevation]) {
      return;
    }
    inputs_.insert(inputs_.begin(), c.charge_uC[kDm]);
    inputs_.pop_back();
    // The next reading is y(k+1) = -a1 y(k) - a2 y(k-1) + b0 u(k+1-d); u(k) was sent after reading y(k).
    const double u = inputs_[static_cast<std::size_t>(m_.delay - 1)];
    const double x = -m_.a1 * x_[0] - m_.a2 * x_[1] + m_.b0 * (u - uRest_);
    x_[1] = x_[0];
    x_[0] = x;
  }

 private:
  ArxModel m_;
  double rest_, uRest_;
  std::vector<double> inputs_;  // index 0 newest
  double x_[2] = {0.0, 0.0};
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
  double sigma_;
};

struct Run {
  std::vector<ActuatorCommand> commands;
  std::vector<State> states;  // after each tick
  std::vector<double> readAngles;
  int ticksIn(State s) const { return static_cast<int>(std::count(states.begin(), states.end(), s)); }
};

// Ticks the procedure on the arm until it is no longer busy (or maxTicks).
Run runOn(StepResponseProcedure& p, ArxArm& arm, int maxTicks = 1000) {
  Run run;
  for (int k = 0; k < maxTicks && p.running(); ++k) {
    const SensorFrame f = arm.read();
    const ActuatorCommand c = p.step(f);
    arm.apply(c);
    run.commands.push_back(c);
    run.states.push_back(p.state());
    run.readAngles.push_back(f.angles[kElevation]);
  }
  return run;
}

bool isSafe(const ActuatorCommand& c) {
  return c.charge_uC == MuscleArray{0, 0, 0, 0} && c.brakes_lock == BrakeArray{true, true, true};
}

double maxPoleRadius(const control::RstDesign& d) {
  double r = 0.0;
  for (const auto& p : d.closed_loop_poles) {
    r = std::max(r, std::abs(p));
  }
  return r;
}

}  // namespace

class TstStepResponseProcedure : public QObject {
  Q_OBJECT

 private slots:
  void idleDoesNothingAndCannotIdentify() {
    StepResponseProcedure p;
    QCOMPARE(p.state(), State::Idle);
    QVERIFY(isSafe(p.step(ArxArm(kShoulder, 0.3, 8.8).read())));
    QCOMPARE(p.progress(), 0.0);
    const auto r = p.identify();
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("not been recorded") != std::string::npos, r.error().c_str());
  }

  void stepLevelsAreTwentyAndSeventyPercentOfTheRange() {
    StepResponseProcedure p;
    p.start(kMedialDeltoid);
    QCOMPARE(p.state(), State::RampingIn);
    QVERIFY(std::abs(p.lowCharge() - 8.8) < 1e-12);
    QVERIFY(std::abs(p.highCharge() - 10.8) < 1e-12);
  }

  void phasesFollowThePaper() {
    StepResponseProcedure p;  // 1 s ramp-in, >= 2 s hold, 6 s step, 3 s lowering
    ArxArm arm(kShoulder, 0.3, 8.8);
    p.start(kMedialDeltoid);
    const Run run = runOn(p, arm);
    QCOMPARE(p.state(), State::Recorded);
    // Ramp-in: 25 ticks from 0 to v_low, only the medial deltoid, every brake locked until the 25th
    // tick, which reaches v_low and already holds (brake released).
    QCOMPARE(run.ticksIn(State::RampingIn), 24);
    for (int k = 0; k < 25; ++k) {
      const ActuatorCommand& c = run.commands[static_cast<std::size_t>(k)];
      QVERIFY(std::abs(c.charge_uC[kDm] - 8.8 * (k + 1) / 25) < 1e-9);
      QCOMPARE(c.brakes_lock, (BrakeArray{k != 24, true, true}));
      // The other muscles get nothing, each exactly (a sum could hide a negative charge beside a positive
      // one, and QCOMPARE against 0.0 lets 1e-12 uC pass).
      for (Muscle m : {Muscle::Biceps, Muscle::DeltoidAnterior, Muscle::DeltoidPosterior}) {
        QVERIFY2(c.charge_uC[index(m)] == 0.0, name(m).data());
      }
    }
    // The still arm holds exactly hold_s (50 ticks) at v_low, then steps to v_high for step_s (150 ticks),
    // then the charge falls steadily from v_high back to v_low over lower_s (75 ticks); only the elevation
    // brake is released throughout.
    int holding = 0;
    int stepping = 0;
    int lowering = 0;
    double previous = 10.8;
    for (std::size_t k = 25; k + 1 < run.commands.size(); ++k) {
      const ActuatorCommand& c = run.commands[k];
      QCOMPARE(c.brakes_lock, (BrakeArray{false, true, true}));
      const double q = c.charge_uC[kDm];
      if (std::abs(q - 8.8) < 1e-12 && stepping == 0) {
        ++holding;
      } else if (std::abs(q - 10.8) < 1e-12 && lowering == 0) {
        ++stepping;
      } else {
        QVERIFY2(q < previous && q > 8.8, qPrintable(QString("tick %1: %2 uC").arg(k).arg(q)));
        ++lowering;
        previous = q;
      }
    }
    QVERIFY2(std::abs(holding - 50) <= 1, qPrintable(QString::number(holding)));
    QVERIFY2(std::abs(stepping - 150) <= 1, qPrintable(QString::number(stepping)));
    QVERIFY2(std::abs(lowering + 1 - 75) <= 1, qPrintable(QString::number(lowering)));
    QVERIFY(previous < 8.8 + 2.0 / 75 + 1e-9);  // the last stimulated tick is one step above v_low
    // The last tick ends it: zero charge, brakes locked, and so is every tick after.
    QVERIFY(isSafe(run.commands.back()));
    QVERIFY(isSafe(p.step(arm.read())));
    QCOMPARE(p.progress(), 1.0);
    // Recorded: the last 1 s of the hold at v_low, then the step's samples at v_high.
    const auto& u = p.charges();
    const auto& y = p.angles();
    QCOMPARE(u.size(), y.size());
    QCOMPARE(u.size(), std::size_t(25 + 150));
    for (std::size_t k = 0; k < u.size(); ++k) {
      QCOMPARE(u[k], k < 25 ? p.lowCharge() : p.highCharge());
    }
    // The angles are the frames' readings, the settled rest first, then the rise (0.32 rad/uC x 2.0 uC);
    // the lowering is not recorded, and it brought the arm back down.
    QCOMPARE(y.front(), 0.3);
    QCOMPARE(y.back(), run.readAngles[25 + 50 + 149]);
    QVERIFY(std::abs(y.back() - (0.3 + 0.32 * 2.0)) < 0.02);
    QVERIFY2(run.readAngles.back() < y.back() - 0.3, qPrintable(QString::number(run.readAngles.back())));
  }

  void progressRisesToOne() {
    StepResponseProcedure p;
    ArxArm arm(kShoulder, 0.3, 8.8);
    p.start(kMedialDeltoid);
    double previous = p.progress();
    QCOMPARE(previous, 0.0);
    while (p.state() != State::Recorded) {
      arm.apply(p.step(arm.read()));
      QVERIFY(p.progress() >= previous && p.progress() <= 1.0);
      previous = p.progress();
    }
    QCOMPARE(p.progress(), 1.0);
  }

  void aRestlessArmStepsAfterTheLongestHold() {
    StepResponseConfig config;
    StepResponseProcedure p(config);
    p.start(kMedialDeltoid);
    int holdTicks = 0;
    for (int k = 0; k < 1000 && p.state() != State::Stepping; ++k) {
      SensorFrame f;
      f.angles_valid = true;
      f.angles[kElevation] = 0.3 + 0.01 * (k % 2);  // 0.01 rad peak to peak, twice the still band
      p.step(f);
      holdTicks += p.state() == State::Holding ? 1 : 0;
    }
    QCOMPARE(p.state(), State::Stepping);
    QVERIFY2(std::abs(holdTicks - 150) <= 1, qPrintable(QString::number(holdTicks)));  // max_hold_s = 6 s
  }

  void identifiesTheKnownModelAndItsDelay_data() {
    QTest::addColumn<int>("delay");
    QTest::newRow("d = 4") << 4;
    QTest::newRow("d = 6 (the paper's)") << 6;
    QTest::newRow("d = 8") << 8;
  }
  void identifiesTheKnownModelAndItsDelay() {
    QFETCH(int, delay);
    ArxModel truth = kShoulder;
    truth.delay = delay;
    StepResponseProcedure p;
    ArxArm arm(truth, 0.3, 8.8);
    p.start(kMedialDeltoid);
    runOn(p, arm);
    QCOMPARE(p.state(), State::Recorded);
    const auto r = p.identify();
    QVERIFY2(r.ok(), r.error().c_str());
    const ArxModel& m = r->fit.model;
    QCOMPARE(m.delay, delay);
    QVERIFY2(std::abs(m.b0 - truth.b0) < 1e-6, qPrintable(QString::number(m.b0)));
    QVERIFY(std::abs(m.a1 - truth.a1) < 1e-6);
    QVERIFY(std::abs(m.a2 - truth.a2) < 1e-6);
    QVERIFY(r->fit.fit_percent > 99.9);
    // The pole-placement design for that model: integral action (R monic with a root at 1) and every
    // closed-loop pole inside the unit circle.
    const control::RstDesign& d = r->design;
    QVERIFY(d.R.size() >= 2);
    QVERIFY(std::abs(d.R.sum()) < 1e-9);
    QVERIFY(maxPoleRadius(d) < 1.0);
  }

  void encoderNoiseStillGivesTheModelClosely() {
    StepResponseProcedure p;
    ArxArm arm(kShoulder, 0.3, 8.8, 0.001, 3);  // 0.06 deg RMS
    p.start(kMedialDeltoid);
    runOn(p, arm);
    QCOMPARE(p.state(), State::Recorded);
    const auto r = p.identify();
    QVERIFY2(r.ok(), r.error().c_str());
    const double gain = identification::staticGain(r->fit.model);
    QVERIFY2(std::abs(gain - 0.32) < 0.03, qPrintable(QString::number(gain)));
    QVERIFY(std::abs(r->fit.model.delay - 6) <= 1);
    QVERIFY(r->fit.fit_percent > 90.0);
  }

  void theAngleGuardEndsTheStepEarly() {
    ArxModel strong = kShoulder;
    strong.b0 = 0.0125;  // 1.0 rad/uC: the step would lift the arm 2.0 rad above 0.3
    StepResponseProcedure p;
    ArxArm arm(strong, 0.3, 8.8);
    p.start(kMedialDeltoid);
    const Run run = runOn(p, arm);
    QCOMPARE(p.state(), State::Recorded);
    QVERIFY(isSafe(run.commands.back()));
    QVERIFY(p.charges().size() < 25 + 150);
    QVERIFY(p.angles().back() > 1.9);
    for (std::size_t k = 0; k + 1 < p.angles().size(); ++k) {
      QVERIFY(p.angles()[k] <= 1.9);
    }
    // What was recorded still identifies the arm.
    const auto r = p.identify();
    QVERIFY2(r.ok(), r.error().c_str());
    QVERIFY(std::abs(identification::staticGain(r->fit.model) - 1.0) < 0.05);
  }

  void stopEndsAtOnceAndKeepsNothingIdentifiable() {
    StepResponseProcedure p;
    ArxArm arm(kShoulder, 0.3, 8.8);
    p.start(kMedialDeltoid);
    for (int k = 0; k < 100; ++k) {
      arm.apply(p.step(arm.read()));
    }
    QCOMPARE(p.state(), State::Stepping);
    p.stop();
    QCOMPARE(p.state(), State::Stopped);
    for (int k = 0; k < 5; ++k) {
      QVERIFY(isSafe(p.step(arm.read())));
    }
    QVERIFY(!p.identify().ok());
    // A new start begins from scratch.
    p.start(kMedialDeltoid);
    QCOMPARE(p.state(), State::RampingIn);
    QVERIFY(p.charges().empty() && p.angles().empty());
    QCOMPARE(p.progress(), 0.0);
  }

  void invalidReadingsAreNotRecordedAndNeverTripTheGuard() {
    StepResponseProcedure p;
    p.start(kMedialDeltoid);
    int ticks = 0;
    int good = 0;
    for (; ticks < 1000 && p.state() != State::Recorded; ++ticks) {
      SensorFrame f;
      f.angles_valid = true;
      f.angles[kElevation] = 0.3;
      if (ticks % 3 == 0) {
        f.angles[kElevation] = std::numeric_limits<double>::quiet_NaN();
      } else if (ticks % 3 == 1) {
        f.angles[kElevation] = 5.0;  // above the guard, but flagged invalid
        f.angles_valid = false;
      }
      const State before = p.state();
      p.step(f);
      good += (before == State::Stepping && ticks % 3 == 2) ? 1 : 0;
    }
    QCOMPARE(p.state(), State::Recorded);
    for (double y : p.angles()) {
      QCOMPARE(y, 0.3);
    }
    // The step ran its full 6 s (the time counts every tick, recorded or not).
    QVERIFY(p.charges().size() <= 25 + 150);
    QCOMPARE(std::count(p.charges().begin(), p.charges().end(), p.highCharge()), std::ptrdiff_t(good));
    QVERIFY2(std::abs(good - 50) <= 1, qPrintable(QString::number(good)));
  }

  void anElbowSlidingThroughItsBrakeEndsTheStepAndIsReported() {
    StepResponseProcedure p;
    ArxArm arm(kShoulder, 0.3, 8.8);
    p.start(kMedialDeltoid);
    Run run;
    int stepTicks = 0;
    for (int k = 0; k < 1000 && p.running(); ++k) {
      SensorFrame f = arm.read();
      // The forearm's load grows with the rising shoulder: the locked elbow sinks 0.1 deg per tick once
      // the step has run 1 s.
      if (p.state() == State::Stepping && ++stepTicks > 25) {
        f.angles[index(Joint::Elbow)] -= (stepTicks - 25) * 0.1 * M_PI / 180.0;
      }
      const ActuatorCommand c = p.step(f);
      arm.apply(c);
      run.commands.push_back(c);
      run.states.push_back(p.state());
    }
    QCOMPARE(p.state(), State::Recorded);
    QVERIFY(p.lockedJointSlid());
    // Past 2 deg after 21 more ticks, far short of the 150-tick step; then the full lowering ramp.
    QVERIFY2(std::abs(run.ticksIn(State::Stepping) - 46) <= 1,
             qPrintable(QString::number(run.ticksIn(State::Stepping))));
    QVERIFY2(std::abs(run.ticksIn(State::Lowering) - 75) <= 1,
             qPrintable(QString::number(run.ticksIn(State::Lowering))));
    QVERIFY(isSafe(run.commands.back()));
    const auto r = p.identify();
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("cannot hold the arm while the shoulder steps: the elbow slid 2.") !=
                 std::string::npos,
             r.error().c_str());
  }

  void anArmThatDoesNotRespondCannotBeIdentified() {
    ArxModel none = kShoulder;
    none.b0 = 0.0;
    StepResponseProcedure p;
    ArxArm arm(none, 0.3, 8.8);
    p.start(kMedialDeltoid);
    runOn(p, arm);
    QCOMPARE(p.state(), State::Recorded);
    const auto r = p.identify();
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("identification failed") != std::string::npos, r.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TstStepResponseProcedure)
#include "tst_step_response_procedure.moc"
