// A trial succeeds when it completes and every movement ends within 3 cm of its target via the tracker:
// 2.9 cm passes, 3.1 cm fails, a movement without a tracker reading fails (never judged by the
// exoskeleton instead), and an aborted trial fails whatever its movements reached.
#include "engine/trials/trial_success.h"

#include <QtTest>

using namespace reachstim::trials;

namespace {

MovementResult movement(const char* name, double trackerDistance_m, bool trackerValid = true) {
  MovementResult m;
  m.name = name;
  m.target_g = {0.4, 0.1, -0.2};
  m.exo_g = m.target_g;  // the exoskeleton says "on target" every time; the rule must not listen
  m.tracker_g = m.target_g + Eigen::Vector3d(0.6, 0.0, 0.8) * trackerDistance_m;  // |(0.6, 0, 0.8)| = 1
  m.tracker_valid = trackerValid;
  return m;
}

TrialRecord trial(std::vector<MovementResult> movements, TrialOutcome outcome = TrialOutcome::Completed) {
  TrialRecord t;
  t.movements = std::move(movements);
  t.outcome = outcome;
  return t;
}

}  // namespace

class TstTrialSuccess : public QObject {
  Q_OBJECT
 private slots:
  void withinThreeCentimetresSucceeds() {
    const TrialSuccess s = judgeTaskSuccess(trial({movement("object", 0.010), movement("mouth", 0.029)}));
    QVERIFY(s.success);
    QCOMPARE(s.failure, SuccessFailure::None);
    QCOMPARE(s.failing_movements, 0);
    QCOMPARE(s.movement, -1);
  }

  void beyondThreeCentimetresFailsAndNamesTheMovement() {
    const TrialSuccess s = judgeTaskSuccess(
        trial({movement("object", 0.029), movement("mouth", 0.031), movement("rest", 0.05)}));
    QVERIFY(!s.success);
    QCOMPARE(s.failure, SuccessFailure::TooFar);
    QCOMPARE(s.movement, 1);
    QVERIFY(std::abs(s.distance_m - 0.031) < 1e-12);
    QCOMPARE(s.failing_movements, 2);
  }

  void noTrackerReadingCountsAsNotWithin() {
    const TrialSuccess s = judgeTaskSuccess(trial({movement("object", 0.0, false), movement("mouth", 0.01)}));
    QVERIFY(!s.success);
    QCOMPARE(s.failure, SuccessFailure::TrackerInvalid);
    QCOMPARE(s.movement, 0);
  }

  void anUnfinishedTrialFailsEvenWithEveryMovementOnTarget() {
    for (TrialOutcome o : {TrialOutcome::Aborted, TrialOutcome::EmergencyStop, TrialOutcome::Interrupted}) {
      const TrialSuccess s = judgeTaskSuccess(trial({movement("object", 0.005)}, o));
      QVERIFY(!s.success);
      QCOMPARE(s.failure, SuccessFailure::NotCompleted);
    }
    QCOMPARE(judgeTaskSuccess(trial({})).failure, SuccessFailure::NoMovements);
  }

  void fractionOverTrials() {
    const std::vector<TrialRecord> trials{trial({movement("a", 0.01)}), trial({movement("a", 0.04)}),
                                          trial({movement("a", 0.02)}, TrialOutcome::Aborted),
                                          trial({movement("a", 0.0299)})};
    QCOMPARE(countTaskSuccesses(trials), 2);
    QCOMPARE(taskSuccessFraction(trials), 0.5);
    QCOMPARE(taskSuccessFraction({}), 0.0);
  }
};

QTEST_GUILESS_MAIN(TstTrialSuccess)
#include "tst_trial_success.moc"
