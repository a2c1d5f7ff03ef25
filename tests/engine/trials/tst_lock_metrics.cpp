// Speed at lock and slide after lock on a constructed 25 Hz sequence with known answers: the backward
// difference at the first locked sample, the largest absolute excursion until the movement's end or the
// brake's next release, a joint never released has no figures; and the quantiles behind the tables.
#include "engine/trials/lock_metrics.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace reachstim;
using namespace reachstim::trials;

namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Elbow (theta_f) angles in deg and its brake per sample, 0.04 s apart; the other joints stay locked.
TrialRecord elbowTrial(const std::vector<double>& elbow_deg, const std::vector<bool>& locked) {
  TrialRecord t;
  for (std::size_t i = 0; i < elbow_deg.size(); ++i) {
    TelemetryRecord s;
    s.time_s = 0.04 * static_cast<double>(i);
    s.angles = {0.3, -0.1, elbow_deg[i] * kRad};
    s.brakes_locked = {true, true, locked[i]};
    t.samples.push_back(s);
  }
  return t;
}

MovementResult span(double start_s, double end_s) {
  MovementResult m;
  m.start_s = start_s;
  m.end_s = end_s;
  return m;
}

}  // namespace

class TstLockMetrics : public QObject {
  Q_OBJECT
 private slots:
  void speedAtLockAndSlideAfterIt() {
    // Released at sample 1, moving 2 deg per sample, locked at sample 4 (arriving at 50 deg/s), then it
    // slides to +1.5 deg, springs back to -0.5 deg, and is released again at sample 9 (a correction)
    // which moves it 10 deg: that must not count as slide.
    const TrialRecord t = elbowTrial({90, 90, 92, 94, 96, 97, 97.5, 96.5, 95.5, 85, 85},
                                     {true, false, false, false, true, true, true, true, true, false, true});
    const MovementLocks locks = movementLocks(t, span(0.0, 0.40));
    const JointLock& elbow = locks[index(Joint::Elbow)];
    QVERIFY(elbow.locked);
    QVERIFY(std::abs(elbow.time_s - 0.16) < 1e-12);
    QVERIFY(std::abs(elbow.speed_deg_s - 50.0) < 1e-9);       // (96 - 94) deg / 0.04 s
    QVERIFY(std::abs(elbow.slide_deg - 1.5) < 1e-9);          // the largest |angle - 96|, up to sample 8
    QVERIFY(!locks[index(Joint::ShoulderElevation)].locked);  // never released: not moved
    QVERIFY(!locks[index(Joint::ShoulderRotation)].locked);

    // The movement's end cuts the window: up to sample 5 (0.20 s) only +1 deg.
    QVERIFY(std::abs(movementLocks(t, span(0.0, 0.20))[index(Joint::Elbow)].slide_deg - 1.0) < 1e-9);
    // A movement that ends before the lock has none.
    QVERIFY(!movementLocks(t, span(0.0, 0.12))[index(Joint::Elbow)].locked);
  }

  void aLockAtTheLastTickOfTheMovementSlidesNothing() {
    const TrialRecord t = elbowTrial({90, 88, 86, 86}, {false, false, true, true});
    const JointLock elbow = movementLocks(t, span(0.0, 0.08))[index(Joint::Elbow)];
    QVERIFY(elbow.locked);
    QVERIFY(std::abs(elbow.speed_deg_s - 50.0) < 1e-9);  // absolute: moving down counts the same
    QCOMPARE(elbow.slide_deg, 0.0);
  }

  void quantilesInterpolateBetweenOrderStatistics() {
    QCOMPARE(quantile({3, 1, 2}, 0.5), 2.0);
    QCOMPARE(quantile({4, 1, 3, 2}, 0.5), 2.5);
    // 21 values 0..20: p95 is the 19th (0-based) exactly; 20 values 1..20: between 19 and 20.
    std::vector<double> v21, v20;
    for (int i = 0; i <= 20; ++i) {
      v21.push_back(i);
    }
    for (int i = 1; i <= 20; ++i) {
      v20.push_back(i);
    }
    QCOMPARE(quantile(v21, 0.95), 19.0);
    QVERIFY(std::abs(quantile(v20, 0.95) - 19.05) < 1e-12);
    QVERIFY(std::isnan(quantile({}, 0.5)));
  }

  void summaryOverMovements() {
    TrialRecord t = elbowTrial({90, 90, 92, 94, 96, 97, 97, 95, 93, 93, 93},
                               {true, false, false, false, true, true, true, false, false, true, true});
    t.movements = {span(0.0, 0.24), span(0.28, 0.40)};  // locks at 0.16 (50 deg/s) and 0.36 (0 deg/s)
    const auto summary = summarizeLocks({t});
    const LockSummary& elbow = summary[index(Joint::Elbow)];
    QCOMPARE(elbow.count, 2);
    QVERIFY(std::abs(elbow.speed_median_deg_s - 25.0) < 1e-9);
    QVERIFY(std::abs(elbow.speed_p95_deg_s - 47.5) < 1e-9);
    QVERIFY(std::abs(elbow.slide_median_deg - 0.5) < 1e-9);  // slides 1 and 0
    QCOMPARE(summary[index(Joint::ShoulderElevation)].count, 0);
  }
};

QTEST_GUILESS_MAIN(TstLockMetrics)
#include "tst_lock_metrics.moc"
