// The pose averager of the set-up (one recorded calibration or teach-in pose): the mean of the valid
// encoder readings over a fixed number of ticks, the tracker's hand counted once per camera sample, the
// "tracker saw the hand" rule (at least half of the ticks) and the peak-to-peak angle spread.
#include "engine/setup/pose_averager.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim;
using reachstim::setup::PoseAverager;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SensorFrame anglesFrame(const JointArray& angles) {
  SensorFrame f;
  f.angles = angles;
  f.angles_valid = true;
  return f;
}

SensorFrame withTracker(SensorFrame f, double time_s, const Eigen::Vector3d& hand_k) {
  f.tracker.time_s = time_s;
  f.tracker.hand_k = hand_k;
  f.tracker.valid = true;
  return f;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  return (a - b).norm() < tol;
}

}  // namespace

class TstPoseAverager : public QObject {
  Q_OBJECT

 private slots:
  void averagesTheAnglesOverTheConfiguredNumberOfTicks() {
    PoseAverager averager(4);
    const JointArray readings[] = {{0.1, 0.2, 0.3}, {0.3, 0.2, 0.5}, {0.2, 0.4, 0.3}, {0.2, 0.0, 0.5}};
    for (int i = 0; i < 4; ++i) {
      QVERIFY(!averager.complete());
      averager.add(anglesFrame(readings[i]));
    }
    QVERIFY(averager.complete());
    QVERIFY(near(averager.meanAngles(), Eigen::Vector3d(0.2, 0.2, 0.4)));
    // Peak to peak per joint: 0.2, 0.4, 0.2; the largest counts.
    QVERIFY(std::abs(averager.angleSpread() - 0.4) < 1e-12);
  }

  void invalidAndNonFiniteReadingsAreSkipped() {
    PoseAverager averager(2);
    SensorFrame invalid = anglesFrame({5.0, 5.0, 5.0});
    invalid.angles_valid = false;
    averager.add(invalid);
    averager.add(anglesFrame({kNaN, 0.0, 0.0}));
    averager.add(anglesFrame({0.0, std::numeric_limits<double>::infinity(), 0.0}));
    QVERIFY(!averager.complete());  // none of them counted
    averager.add(anglesFrame({1.0, 2.0, 3.0}));
    averager.add(anglesFrame({1.0, 2.0, 3.0}));
    QVERIFY(averager.complete());
    QVERIFY(near(averager.meanAngles(), Eigen::Vector3d(1.0, 2.0, 3.0)));
    QCOMPARE(averager.angleSpread(), 0.0);
    // The tracker of a skipped tick is not counted either.
    PoseAverager tracked(2);
    SensorFrame noAngles = withTracker(anglesFrame({0, 0, 0}), 0.1, {9, 9, 9});
    noAngles.angles_valid = false;
    tracked.add(noAngles);
    tracked.add(withTracker(anglesFrame({0, 0, 0}), 0.2, {1, 1, 1}));
    tracked.add(anglesFrame({0, 0, 0}));
    QVERIFY(tracked.complete());
    QVERIFY(near(tracked.meanHand_k(), Eigen::Vector3d(1, 1, 1)));
  }

  void eachCameraSampleCountsOnce() {
    // The 25 Hz tick sees the same (slower) camera frame twice: it must not weigh double.
    PoseAverager averager(4);
    averager.add(withTracker(anglesFrame({0, 0, 0}), 1.00, {1.0, 0.0, 0.0}));
    averager.add(withTracker(anglesFrame({0, 0, 0}), 1.00, {1.0, 0.0, 0.0}));
    averager.add(withTracker(anglesFrame({0, 0, 0}), 1.00, {1.0, 0.0, 0.0}));
    averager.add(withTracker(anglesFrame({0, 0, 0}), 1.05, {0.0, 2.0, 0.0}));
    QVERIFY(averager.complete());
    QVERIFY(near(averager.meanHand_k(), Eigen::Vector3d(0.5, 1.0, 0.0)));
    QVERIFY(averager.trackerSeen());  // 2 camera samples in 4 ticks: exactly half
  }

  void trackerSeenNeedsAtLeastHalfOfTheTicks_data() {
    QTest::addColumn<int>("ticks");
    QTest::addColumn<int>("withHand");
    QTest::addColumn<bool>("seen");
    QTest::newRow("none") << 10 << 0 << false;
    QTest::newRow("4 of 10") << 10 << 4 << false;
    QTest::newRow("5 of 10") << 10 << 5 << true;
    QTest::newRow("all") << 10 << 10 << true;
    QTest::newRow("1 of 1") << 1 << 1 << true;
  }
  void trackerSeenNeedsAtLeastHalfOfTheTicks() {
    QFETCH(int, ticks);
    QFETCH(int, withHand);
    QFETCH(bool, seen);
    PoseAverager averager(ticks);
    for (int i = 0; i < ticks; ++i) {
      SensorFrame f = anglesFrame({0.1, 0.2, 0.3});
      if (i < withHand) {
        f = withTracker(f, 0.04 * i, {0.1, 0.2, 1.0});
      }
      averager.add(f);
    }
    QVERIFY(averager.complete());
    QCOMPARE(averager.trackerSeen(), seen);
  }

  void invalidOrNonFiniteHandIsNotCounted() {
    PoseAverager averager(3);
    SensorFrame dropout = withTracker(anglesFrame({0, 0, 0}), 0.0, {7, 7, 7});
    dropout.tracker.valid = false;
    averager.add(dropout);
    averager.add(withTracker(anglesFrame({0, 0, 0}), 0.04, {kNaN, 0.0, 0.0}));
    averager.add(withTracker(anglesFrame({0, 0, 0}), 0.08, {0.2, 0.4, 0.6}));
    QVERIFY(averager.complete());
    QVERIFY(near(averager.meanHand_k(), Eigen::Vector3d(0.2, 0.4, 0.6)));
    QVERIFY(!averager.trackerSeen());  // 1 usable camera sample in 3 ticks
  }

  void restartForgetsEverythingButTheSampleCount() {
    PoseAverager averager(2);
    averager.add(withTracker(anglesFrame({1, 1, 1}), 0.0, {1, 1, 1}));
    averager.add(withTracker(anglesFrame({2, 2, 2}), 0.04, {1, 1, 1}));
    QVERIFY(averager.complete());
    averager.restart();
    QVERIFY(!averager.complete());
    QVERIFY(!averager.trackerSeen());
    averager.add(anglesFrame({0.5, 0.5, 0.5}));
    QVERIFY(!averager.complete());
    // The camera sample seen before the restart (time 0.04) counts again after it.
    averager.add(withTracker(anglesFrame({0.5, 0.5, 0.5}), 0.04, {3, 3, 3}));
    QVERIFY(averager.complete());
    QVERIFY(near(averager.meanAngles(), Eigen::Vector3d(0.5, 0.5, 0.5)));
    QVERIFY(near(averager.meanHand_k(), Eigen::Vector3d(3, 3, 3)));
    QCOMPARE(averager.angleSpread(), 0.0);
  }

  void emptyAveragerReportsFiniteZeroMeans() {
    const PoseAverager averager(3);
    QVERIFY(!averager.complete());
    QVERIFY(!averager.trackerSeen());
    QVERIFY(near(averager.meanAngles(), Eigen::Vector3d::Zero()));
    QVERIFY(near(averager.meanHand_k(), Eigen::Vector3d::Zero()));
  }
};

QTEST_GUILESS_MAIN(TstPoseAverager)
#include "tst_pose_averager.moc"
