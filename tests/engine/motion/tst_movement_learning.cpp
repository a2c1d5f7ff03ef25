// Trial-to-trial learning of the start charges (engine/motion/movement_learning.h): the table's update
// rule and bounds, and on the virtual patient (S1) that a repeated movement needs less controller time
// with learning than without, and ends as close to its target.
#include "engine/motion/movement_learning.h"
#include "tests/engine/motion/patient_bench.h"

#include <QtTest>

#include <cmath>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::calibrate;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::deg;
using reachstim::motion_test::freshPatient;
using reachstim::motion_test::holdLocked;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runMovement;

namespace {

struct Repetition {
  double active_s = 0.0;
  double worstError_deg = 0.0;  // largest joint error 1 s after the movement ended (true angles)
  MovementOutcome outcome = MovementOutcome::Reached;
};

}  // namespace

class TstMovementLearning : public QObject {
  Q_OBJECT
  CalibratedSubject s1_;

  // The same movement (rotation inward and elbow flexion from the rest pose) repeated on one patient,
  // with a rest between repetitions, as the task's repetitions are. As in the task, the arm is moved back
  // (an elbow extension) before the next repetition, so that repetition's elbow does not start from the
  // charge its own flexion was locked with, which is what learning would learn.
  std::vector<Repetition> repeat(bool learning, int times, MovementLearning* table = nullptr) {
    std::vector<Repetition> out;
    const auto patient = freshPatient(s1_);
    if (!patient) {
      return out;
    }
    MoverSetup setup = motion_test::moverSetup(s1_, true);
    setup.config.learning = learning;
    SequentialMover mover;
    mover.configure(setup);
    const auto& biceps = muscle(s1_.calibration.stimulation, Muscle::Biceps);
    mover.setStoredIntensities(muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC,
                               0.5 * (biceps.threshold_uC + biceps.max_uC));
    const JointArray start{0.26, 0.0, 1.2};
    const JointArray target{0.26, 25 * kDeg, 100 * kDeg};
    for (int k = 0; k < times; ++k) {
      placeAt(*patient, start);
      mover.setStoredReferences(start);
      const auto run = runMovement(
          *patient, mover, MovementCommand::toAngles(target), [](int) {}, 6000, 3);
      Repetition r;
      r.active_s = mover.activeSeconds();
      r.outcome = mover.outcome();
      for (int j = 1; j < 3; ++j) {
        r.worstError_deg = std::max(r.worstError_deg, std::abs(deg(run.finalTruth[j] - target[j])));
      }
      out.push_back(r);
      holdLocked(*patient, 20.0);
      runMovement(*patient, mover, MovementCommand::toAngles(start));
      holdLocked(*patient, 2.0);
    }
    if (table) {
      *table = mover.learning();
    }
    return out;
  }

 private slots:
  void initTestCase() {
    s1_ = calibrate("S1");
    QVERIFY(s1_.patient);
  }

  void updateRuleAndBounds() {
    MovementLearning table;
    table.bindTask("drinking");
    QVERIFY(table.find(0, 2) == nullptr);
    table.learn(0, 2, 3.0, 0.7, 0.0, 5.0);  // the first observation is taken as it is
    QCOMPARE(table.find(0, 2)->start_uC, 3.0);
    table.learn(0, 2, 4.0, 0.7, 0.0, 5.0);  // then s + g (onset - s)
    QVERIFY(std::abs(table.find(0, 2)->start_uC - 3.7) < 1e-12);
    table.learn(0, 2, 40.0, 1.0, 0.0, 5.0);  // never beyond the calibrated range
    QCOMPARE(table.find(0, 2)->start_uC, 5.0);
    table.learn(1, 1, -9.0, 0.7, -2.0, 3.0);  // the rotation's posterior side is negative
    QCOMPARE(table.find(1, 1)->start_uC, -2.0);
    table.backOff(0, 2, 1.0);  // off target: halfway back to the law's own start
    QCOMPARE(table.find(0, 2)->start_uC, 3.0);
    table.learn(0, 2, std::nan(""), 0.7, 0.0, 5.0);  // nothing to learn from
    QCOMPARE(table.find(0, 2)->start_uC, 3.0);
    table.learn(MovementLearning::kMaxMovements, 0, 1.0, 0.7, 0.0, 5.0);  // out of range: ignored
    table.learn(-1, 0, 1.0, 0.7, 0.0, 5.0);
    QCOMPARE(table.updates(), 5);
    table.bindTask("drinking");  // the same task keeps what it learned
    QVERIFY(table.find(0, 2) != nullptr);
    table.bindTask("alarm_button");  // another task starts afresh
    QVERIFY(table.find(0, 2) == nullptr);
    QCOMPARE(table.updates(), 0);
  }

  void aRepeatedMovementNeedsLessTime() {
    constexpr int kTimes = 6;
    MovementLearning learned;
    const auto with = repeat(true, kTimes, &learned);
    const auto without = repeat(false, kTimes);
    QCOMPARE(with.size(), std::size_t(kTimes));
    QCOMPARE(without.size(), std::size_t(kTimes));
    QString report;
    double withTime = 0.0, withoutTime = 0.0, withError = 0.0, withoutError = 0.0;
    for (int k = 0; k < kTimes; ++k) {
      report += QString(" %1/%2 s (%3/%4 deg)")
                    .arg(with[k].active_s, 0, 'f', 2)
                    .arg(without[k].active_s, 0, 'f', 2)
                    .arg(with[k].worstError_deg, 0, 'f', 2)
                    .arg(without[k].worstError_deg, 0, 'f', 2);
      if (k > 0) {
        withTime += with[k].active_s / (kTimes - 1);
        withoutTime += without[k].active_s / (kTimes - 1);
        withError += with[k].worstError_deg / (kTimes - 1);
        withoutError += without[k].worstError_deg / (kTimes - 1);
      }
    }
    qInfo("with/without learning:%s", qPrintable(report));
    // The first repetition has nothing to start from: the same as without learning.
    QVERIFY2(std::abs(with[0].active_s - without[0].active_s) < 1e-9, qPrintable(report));
    // The later ones start near the charges the movement needed: faster on average (the shipped laws'
    // slides after the lock and their corrections still vary from one repetition to the next). Since the
    // elbow's own start is the whole charge it was last locked with (MotionConfig::elbow_ramp_fraction),
    // the margin is smaller: 4.50 vs 5.23 s here (with half of it 3.76 vs 6.94 s) ...
    QVERIFY2(withTime < 0.9 * withoutTime, qPrintable(report));
    // ... and as accurate.
    QVERIFY2(withError < withoutError + 0.3, qPrintable(report));
    // What was learned stays inside the calibrated ranges.
    const auto& stim = s1_.calibration.stimulation;
    const LearnedStart* elbow = learned.find(3, 2);
    const LearnedStart* rotation = learned.find(3, 1);
    QVERIFY(elbow && rotation);
    QVERIFY(elbow->start_uC >= 0.0 && elbow->start_uC <= muscle(stim, Muscle::Biceps).max_uC);
    QVERIFY(rotation->start_uC >= -muscle(stim, Muscle::DeltoidPosterior).max_uC &&
            rotation->start_uC <= muscle(stim, Muscle::DeltoidAnterior).max_uC);
  }

  void aTrackerOffsetIsKeptPerMovementAndBounded() {
    MovementLearning table;
    QVERIFY(table.bindTask("drinking"));
    QVERIFY(!table.trackerOffset(1));
    table.learnTrackerOffset(1, {0.01, -0.02, 0.005}, 0.06);
    QVERIFY(table.trackerOffset(1));
    QCOMPARE(table.trackerOffset(1)->offset_m[1], -0.02);
    QVERIFY(!table.trackerOffset(0));                      // per movement
    table.learnTrackerOffset(2, {0.05, 0.05, 0.0}, 0.06);  // 7.1 cm: beyond the bound, not learned
    QVERIFY(!table.trackerOffset(2));
    table.learnTrackerOffset(3, {std::nan(""), 0.0, 0.0}, 0.06);
    QVERIFY(!table.trackerOffset(3));
    table.learnTrackerOffset(MovementLearning::kMaxMovements, {0.0, 0.0, 0.0}, 0.06);  // no slot: ignored
    QVERIFY(!table.bindTask("drinking"));  // the same task keeps it
    QVERIFY(table.trackerOffset(1));
    QVERIFY(table.bindTask("eating"));  // another task forgets it
    QVERIFY(!table.trackerOffset(1));
  }
};

QTEST_GUILESS_MAIN(TstMovementLearning)
#include "tst_movement_learning.moc"
