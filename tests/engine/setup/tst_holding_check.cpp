// The holding check of the teach-in (engine/setup/holding_check.h): an arm the locked brakes hold is Held
// after the watched second, one that slides past the limit is Slid with the joint and how far, invalid
// readings neither anchor nor count, and the message names the pose, the joint and the slide. The teach-in's
// recording (engine/setup/teach_recording.h) averages the held second and stops on a slide.
#include "engine/setup/holding_check.h"
#include "engine/setup/teach_recording.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace reachstim;
using reachstim::setup::HoldingCheck;
using reachstim::setup::TeachRecording;

namespace {

constexpr double kDeg = M_PI / 180.0;

SensorFrame at(double theta_u, double phi_u, double theta_f) {
  SensorFrame f;
  f.angles = {theta_u, phi_u, theta_f};
  f.angles_valid = true;
  return f;
}

}  // namespace

class TstHoldingCheck : public QObject {
  Q_OBJECT

 private slots:
  void aTaughtPoseIsTheMeanOfTheHeldSecondAndASlidOneIsNotTaught() {
    TeachRecording still;
    QCOMPARE(still.step(at(0.5, 0.2, 1.0)), TeachRecording::State::Idle);
    still.start();
    int ticks = 0;
    while (still.state() == TeachRecording::State::Recording && ticks < 100) {
      still.step(at(0.5 + (ticks % 2 ? 0.001 : -0.001), 0.2, 1.0));
      ++ticks;
    }
    QCOMPARE(still.state(), TeachRecording::State::Taught);
    QCOMPARE(ticks, 25);  // the averager's 25 samples and the holding check's second end together
    QVERIFY((still.meanAngles() - Eigen::Vector3d(0.5, 0.2, 1.0)).norm() < 1e-3);

    TeachRecording sliding;
    sliding.start();
    ticks = 0;
    while (sliding.state() == TeachRecording::State::Recording && ticks < 100) {
      sliding.step(at(0.6, 0.87, 2.2 - ticks * 0.3 * kDeg));
      ++ticks;
    }
    QCOMPARE(sliding.state(), TeachRecording::State::Slid);
    QCOMPARE(sliding.slidJoint(), Joint::Elbow);
    QVERIFY(sliding.slid_rad() > 2 * kDeg);
  }

  void idleUntilStarted() {
    HoldingCheck check;
    QCOMPARE(check.step(at(0.5, 0.2, 1.0)), HoldingCheck::State::Idle);
  }

  void anArmThatSettlesALittleIsHeldAfterOneSecond() {
    HoldingCheck check;
    check.start();
    int ticks = 0;
    // Settles 1.5 deg in the shells (under the 2 deg limit), then stays.
    while (check.state() == HoldingCheck::State::Watching && ticks < 100) {
      const double sink = std::min(ticks, 10) * 0.15 * kDeg;
      check.step(at(0.6 - sink, 0.87, 2.2));
      ++ticks;
    }
    QCOMPARE(check.state(), HoldingCheck::State::Held);
    QCOMPARE(ticks, 25);  // watch_s = 1 s at 25 Hz
    QVERIFY(std::abs(check.slid_rad() - 1.5 * kDeg) < 1e-9);
    QCOMPARE(check.slidJoint(), Joint::ShoulderElevation);
    // Held stays held: later readings do not change the verdict.
    QCOMPARE(check.step(at(0.0, 0.0, 0.0)), HoldingCheck::State::Held);
  }

  void aSlidingJointIsReportedOnceItPassesTheLimit() {
    HoldingCheck check;
    check.start();
    int ticks = 0;
    // The elbow slides 0.3 deg per reading: past 2 deg on the 8th (2.1 deg).
    while (check.state() == HoldingCheck::State::Watching && ticks < 100) {
      check.step(at(0.6, 0.87, 2.2 - ticks * 0.3 * kDeg));
      ++ticks;
    }
    QCOMPARE(check.state(), HoldingCheck::State::Slid);
    QCOMPARE(ticks, 8);
    QCOMPARE(check.slidJoint(), Joint::Elbow);
    QVERIFY(check.slid_rad() > 2.0 * kDeg && check.slid_rad() < 2.5 * kDeg);
    // A new start watches afresh.
    check.start();
    QCOMPARE(check.state(), HoldingCheck::State::Watching);
    QCOMPARE(check.slid_rad(), 0.0);
  }

  void onlyTheWatchedJointsCount() {
    HoldingCheck check;
    check.start({false, true, true});  // the shoulder's brake is released: it moves by design
    for (int k = 0; k < 25; ++k) {
      check.step(at(0.3 + k * 1.0 * kDeg, 0.87, 2.2));
    }
    QCOMPARE(check.state(), HoldingCheck::State::Held);
    QCOMPARE(check.slid_rad(), 0.0);
  }

  void invalidReadingsNeitherAnchorNorCount() {
    HoldingCheck check;
    check.start();
    SensorFrame nan = at(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    SensorFrame flagged = at(3.0, 3.0, 3.0);
    flagged.angles_valid = false;
    for (int k = 0; k < 50; ++k) {
      check.step(k % 2 ? nan : flagged);
    }
    QCOMPARE(check.state(), HoldingCheck::State::Watching);
    for (int k = 0; k < 25; ++k) {
      check.step(at(0.6, 0.87, 2.2));
    }
    QCOMPARE(check.state(), HoldingCheck::State::Held);
    QCOMPARE(check.slid_rad(), 0.0);
  }

  void theMessageSaysWhatCannotBeHeldAndWhatToDo() {
    const std::string m = setup::teachCannotHoldMessage("mouth", Joint::ShoulderElevation, 2.34 * kDeg);
    QVERIFY2(m.find("cannot hold the arm at the mouth pose") != std::string::npos, m.c_str());
    QVERIFY2(m.find("shoulder elevation slid 2.3 deg") != std::string::npos, m.c_str());
    QVERIFY2(m.find("teach it again") != std::string::npos, m.c_str());
    const std::string step = setup::cannotHoldMessage("while the shoulder steps", Joint::Elbow, 0.1);
    QVERIFY2(step.find("cannot hold the arm while the shoulder steps: the elbow slid 5.7 deg") !=
                 std::string::npos,
             step.c_str());
  }
};

QTEST_GUILESS_MAIN(TstHoldingCheck)
#include "tst_holding_check.moc"
