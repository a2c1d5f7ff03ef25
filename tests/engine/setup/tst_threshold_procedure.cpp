// The stimulation-threshold procedure of paper section 2.3: per muscle a slow charge ramp with only that
// muscle's joint unbraked, "motion visible" recording the onset and "maximum tolerated" the upper bound
// (ending the muscle), stop zeroing everything, and the rule for when the set-up can continue.
#include "engine/setup/threshold_procedure.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim;
using reachstim::setup::jointOf;
using reachstim::setup::ThresholdConfig;
using reachstim::setup::ThresholdProcedure;

namespace {

using State = ThresholdProcedure::State;

bool isSafe(const ActuatorCommand& c) {
  return c.charge_uC == MuscleArray{0, 0, 0, 0} && c.brakes_lock == BrakeArray{true, true, true};
}

// The arm at rest in mid-range, as the therapist places it for a ramp.
SensorFrame placed(double theta_u_deg = 30.0, double phi_u_deg = 10.0, double theta_f_deg = 60.0) {
  SensorFrame f;
  f.angles = {theta_u_deg * kDegree, phi_u_deg * kDegree, theta_f_deg * kDegree};
  return f;
}

// Ramps for `ticks` ticks and returns the last command.
ActuatorCommand ramp(ThresholdProcedure& p, int ticks) {
  ActuatorCommand last;
  for (int i = 0; i < ticks; ++i) {
    last = p.step(placed());
  }
  return last;
}

// One muscle from start to "maximum tolerated", onset pressed after `onsetTicks` (none when < 0).
void calibrateMuscle(ThresholdProcedure& p, Muscle m, int onsetTicks, int maxTicks) {
  p.start(m);
  for (int i = 1; i <= maxTicks; ++i) {
    p.step(SensorFrame{});
    if (i == onsetTicks) {
      p.motionVisible();
    }
  }
  p.maximumTolerated();
}

}  // namespace

class TstThresholdProcedure : public QObject {
  Q_OBJECT

 private slots:
  void eachMuscleMovesItsTableOneJoint() {
    QCOMPARE(jointOf(Muscle::Biceps), Joint::Elbow);
    QCOMPARE(jointOf(Muscle::DeltoidAnterior), Joint::ShoulderRotation);
    QCOMPARE(jointOf(Muscle::DeltoidPosterior), Joint::ShoulderRotation);
    QCOMPARE(jointOf(Muscle::DeltoidMedial), Joint::ShoulderElevation);
  }

  void idleStimulatesNothing() {
    ThresholdProcedure p;
    QCOMPARE(p.state(), State::Idle);
    QVERIFY(isSafe(p.step(SensorFrame{})));
    QCOMPARE(p.charge(), 0.0);
    QVERIFY(!p.complete());
  }

  void rampStimulatesOnlyTheMuscleWithOnlyItsJointUnbraked_data() {
    QTest::addColumn<int>("muscleIndex");
    for (Muscle m : kAllMuscles) {
      QTest::newRow(name(m).data()) << int(index(m));
    }
  }
  void rampStimulatesOnlyTheMuscleWithOnlyItsJointUnbraked() {
    QFETCH(int, muscleIndex);
    const auto m = static_cast<Muscle>(muscleIndex);
    ThresholdConfig config;
    config.ramp_uC_per_s = 2.0;
    ThresholdProcedure p(config);
    p.start(m);
    QCOMPARE(p.state(), State::Ramping);
    QCOMPARE(p.muscle(), m);
    double previous = 0.0;
    for (int k = 1; k <= 50; ++k) {
      const ActuatorCommand c = p.step(placed());
      // 2 uC/s at 25 Hz: 0.08 uC per tick.
      QVERIFY(std::abs(c.charge_uC[index(m)] - 0.08 * k) < 1e-9);
      QVERIFY(c.charge_uC[index(m)] > previous);
      previous = c.charge_uC[index(m)];
      QCOMPARE(p.charge(), c.charge_uC[index(m)]);
      for (Muscle other : kAllMuscles) {
        if (other != m) {
          QCOMPARE(c.charge_uC[index(other)], 0.0);
        }
      }
      for (Joint j : kAllJoints) {
        QCOMPARE(c.brakes_lock[index(j)], j != jointOf(m));
      }
    }
  }

  void theRampNeverPassesTheSearchLimit() {
    ThresholdConfig config;
    config.ramp_uC_per_s = 10.0;  // 0.4 uC per tick
    config.search_limit_uC = 3.0;
    ThresholdProcedure p(config);
    p.start(Muscle::Biceps);
    const ActuatorCommand c = ramp(p, 100);
    QCOMPARE(c.charge_uC[index(Muscle::Biceps)], 3.0);
    QCOMPARE(p.state(), State::Ramping);  // the therapist still has to end it
  }

  void onsetAndMaximumAreTheChargesWhenPressed() {
    ThresholdProcedure p;  // 1 uC/s: 0.04 uC per tick
    p.start(Muscle::DeltoidMedial);
    ramp(p, 100);
    p.motionVisible();
    QVERIFY(p.thresholdFound(Muscle::DeltoidMedial));
    QVERIFY(!p.maximumFound(Muscle::DeltoidMedial));
    QCOMPARE(p.state(), State::Ramping);  // the onset does not end the muscle
    ramp(p, 150);
    p.maximumTolerated();
    QVERIFY(p.maximumFound(Muscle::DeltoidMedial));
    const MuscleCalibration& dm = muscle(p.result(), Muscle::DeltoidMedial);
    QVERIFY(std::abs(dm.threshold_uC - 4.0) < 1e-9);
    QVERIFY(std::abs(dm.max_uC - 10.0) < 1e-9);
    // The muscle is done: zero charge, all brakes locked.
    QCOMPARE(p.state(), State::Idle);
    QCOMPARE(p.charge(), 0.0);
    QVERIFY(isSafe(p.step(SensorFrame{})));
    // The other muscles are untouched.
    QVERIFY(!p.thresholdFound(Muscle::Biceps) && !p.maximumFound(Muscle::Biceps));
    QCOMPARE(muscle(p.result(), Muscle::Biceps).max_uC, 0.0);
  }

  void maximumWithoutVisibleOnsetRecordsAZeroOnset() {
    ThresholdProcedure p;
    p.start(Muscle::Biceps);
    ramp(p, 60);
    p.maximumTolerated();
    QVERIFY(!p.thresholdFound(Muscle::Biceps));
    QCOMPARE(muscle(p.result(), Muscle::Biceps).threshold_uC, 0.0);
    QVERIFY(std::abs(muscle(p.result(), Muscle::Biceps).max_uC - 2.4) < 1e-9);
  }

  void eventsOutsideARampAreIgnored() {
    ThresholdProcedure p;
    p.motionVisible();  // Idle, before any start
    p.maximumTolerated();
    QVERIFY(!p.thresholdFound(Muscle::Biceps) && !p.maximumFound(Muscle::Biceps));
    QCOMPARE(p.state(), State::Idle);
    // After a muscle is done, a late press does not change its result.
    calibrateMuscle(p, Muscle::Biceps, 25, 50);
    const MuscleCalibration before = muscle(p.result(), Muscle::Biceps);
    p.motionVisible();
    p.maximumTolerated();
    QCOMPARE(muscle(p.result(), Muscle::Biceps).threshold_uC, before.threshold_uC);
    QCOMPARE(muscle(p.result(), Muscle::Biceps).max_uC, before.max_uC);
  }

  void stopZeroesAtOnceAndIgnoresLaterPresses() {
    ThresholdProcedure p;
    p.start(Muscle::DeltoidAnterior);
    ramp(p, 40);
    QVERIFY(p.charge() > 1.0);
    p.stop();
    QCOMPARE(p.state(), State::Stopped);
    QCOMPARE(p.charge(), 0.0);
    for (int i = 0; i < 10; ++i) {
      QVERIFY(isSafe(p.step(SensorFrame{})));
    }
    p.motionVisible();
    p.maximumTolerated();
    QVERIFY(!p.thresholdFound(Muscle::DeltoidAnterior) && !p.maximumFound(Muscle::DeltoidAnterior));
    QCOMPARE(p.state(), State::Stopped);
    // A new start ramps from zero again.
    p.start(Muscle::DeltoidAnterior);
    QVERIFY(std::abs(p.step(SensorFrame{}).charge_uC[index(Muscle::DeltoidAnterior)] - 0.04) < 1e-12);
  }

  void theFrameDoesNotSteerTheRamp() {
    // The therapist's eyes decide, not the sensors: a frame full of NaN ramps exactly like a good one.
    SensorFrame bad;
    bad.angles = {std::nan(""), std::nan(""), std::nan("")};
    bad.angles_valid = false;
    ThresholdProcedure a;
    ThresholdProcedure b;
    a.start(Muscle::Biceps);
    b.start(Muscle::Biceps);
    for (int i = 0; i < 30; ++i) {
      QCOMPARE(a.step(bad).charge_uC, b.step(SensorFrame{}).charge_uC);
    }
  }

  // docs/SAFETY.md "The arm never falls": the ramp must not throw the free arm.
  void theJointLocksOnceItHasMovedFifteenDegreesAndTheRampGoesOn() {
    ThresholdProcedure p;
    p.start(Muscle::DeltoidMedial);
    const std::size_t u = index(Joint::ShoulderElevation);
    QVERIFY(!p.step(placed(20.0)).brakes_lock[u]);
    QVERIFY(!p.step(placed(34.0)).brakes_lock[u]);  // 14 deg: still free
    QVERIFY(!p.holding());
    const ActuatorCommand locked = p.step(placed(35.5));
    QVERIFY(locked.brakes_lock[u]);
    QVERIFY(p.holding());
    const double charge = locked.charge_uC[index(Muscle::DeltoidMedial)];
    QVERIFY(charge > 0.0);
    // Stays locked even if the joint comes back, and the charge keeps rising.
    const ActuatorCommand later = p.step(placed(35.5));
    QVERIFY(later.brakes_lock[u]);
    QVERIFY(later.charge_uC[index(Muscle::DeltoidMedial)] > charge);
    // Sinking 15 deg counts too (a muscle too weak to lift the arm): the next ramp locks as well.
    p.start(Muscle::DeltoidMedial);
    p.step(placed(30.0));
    QVERIFY(p.step(placed(14.0)).brakes_lock[u]);
  }

  void theJointLocksBeforeTheEndOfItsRange() {
    ThresholdProcedure p;
    p.start(Muscle::Biceps);
    const std::size_t f = index(Joint::Elbow);
    QVERIFY(!p.step(placed(30.0, 0.0, 138.0)).brakes_lock[f]);
    QVERIFY(p.step(placed(30.0, 0.0, 146.0)).brakes_lock[f]);  // 150 deg range: 4 deg from its end
  }

  void aMuscleThatSlipsItsLockedBrakeEndsItsRampThere() {
    ThresholdProcedure p;
    p.start(Muscle::Biceps);
    const std::size_t f = index(Joint::Elbow);
    p.step(placed(30.0, 0.0, 20.0));
    p.step(placed(30.0, 0.0, 36.0));  // locked here
    for (int i = 0; i < 10; ++i) {
      QVERIFY(p.step(placed(30.0, 0.0, 37.0)).brakes_lock[f]);  // came to rest 1 deg on, held
    }
    QCOMPARE(p.state(), State::Ramping);
    const double charge = p.charge();
    QVERIFY(isSafe(p.step(placed(30.0, 0.0, 38.6))));  // 1.6 deg through the brake
    QCOMPARE(p.state(), State::Idle);
    QVERIFY(p.maximumFound(Muscle::Biceps));
    QVERIFY(p.brakeLimited(Muscle::Biceps));
    QVERIFY(std::abs(p.result()[index(Muscle::Biceps)].max_uC - charge) < 1e-12);
  }

  void completeNeedsEveryMaximumAndTheMedialDeltoidOnset() {
    ThresholdProcedure p;
    calibrateMuscle(p, Muscle::Biceps, -1, 50);
    calibrateMuscle(p, Muscle::DeltoidAnterior, -1, 50);
    calibrateMuscle(p, Muscle::DeltoidPosterior, 20, 50);
    QVERIFY(!p.complete());  // the medial deltoid is missing
    calibrateMuscle(p, Muscle::DeltoidMedial, -1, 200);
    QVERIFY(!p.complete());  // its onset is required (its controller works between onset and maximum)
    calibrateMuscle(p, Muscle::DeltoidMedial, 100, 200);
    QVERIFY(p.complete());
    const MuscleCalibration& dm = muscle(p.result(), Muscle::DeltoidMedial);
    QVERIFY(std::abs(dm.threshold_uC - 4.0) < 1e-9 && std::abs(dm.max_uC - 8.0) < 1e-9);
    // Starting a muscle again discards its results until it is done again.
    p.start(Muscle::Biceps);
    QVERIFY(!p.maximumFound(Muscle::Biceps));
    QVERIFY(!p.complete());
    ramp(p, 75);
    p.maximumTolerated();
    QVERIFY(p.complete());
    QVERIFY(std::abs(muscle(p.result(), Muscle::Biceps).max_uC - 3.0) < 1e-9);
  }

  void medialDeltoidOnsetAtItsMaximumIsNotComplete() {
    // Onset and maximum pressed at the same charge leave no range for the shoulder controller.
    ThresholdProcedure p;
    for (Muscle m : {Muscle::Biceps, Muscle::DeltoidAnterior, Muscle::DeltoidPosterior}) {
      calibrateMuscle(p, m, -1, 50);
    }
    calibrateMuscle(p, Muscle::DeltoidMedial, 120, 120);
    QVERIFY(p.thresholdFound(Muscle::DeltoidMedial) && p.maximumFound(Muscle::DeltoidMedial));
    QVERIFY(!p.complete());
  }
};

QTEST_GUILESS_MAIN(TstThresholdProcedure)
#include "tst_threshold_procedure.moc"
