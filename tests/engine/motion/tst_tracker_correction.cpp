// The tracker's final correction (engine/motion/tracker_correction.h) on constructed tracker readings: a
// measured error leads to joint targets that move the hand by it (to aim_m from the target), an invalid or
// old tracker and an error under the threshold make none, and a shift outside the workspace is refused.
#include "engine/motion/tracker_correction.h"

#include "engine/kinematics/inverse_kinematics.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::motion;

namespace {

Eigen::Vector3d vec(const JointArray& a) {
  return {a[0], a[1], a[2]};
}

}  // namespace

class TstTrackerCorrection : public QObject {
  Q_OBJECT
  ArmGeometry arm_;  // the default geometry
  JointLimits limits_;
  TrackerTransform camera_;  // a camera turned and moved, so the test also checks the transform is used
  JointArray placed_{40 * kDegree, 10 * kDegree, 70 * kDegree};  // where the mover placed the joints
  Eigen::Vector3d exo_ = Eigen::Vector3d::Zero();                // the hand there, by the exoskeleton

  TrackerCorrection make(TrackerCorrectionConfig config = {}) {
    TrackerCorrection c;
    c.configure(config, arm_, limits_, camera_, 1.0 * kDegree);
    return c;
  }

  // A valid camera frame seeing the hand at `hand_g` (global frame) at time `t`.
  TrackerSample seen(const Eigen::Vector3d& hand_g, double t) const {
    return TrackerSample{t, camera_.toTracker(hand_g), true};
  }

  // Feeds one frame per 40 ms tick from t = 0 until a decision; the samples alternate +-noise.
  TrackerCheck run(TrackerCorrection& c, const Eigen::Vector3d& hand_g, bool valid = true,
                   double noise_m = 0.0) {
    c.beginCheck(0.0);
    for (int k = 0; k < 100; ++k) {
      const double t = 0.04 * k;
      TrackerSample s = seen(hand_g + Eigen::Vector3d(0, 0, (k % 2 ? noise_m : -noise_m)), t);
      s.valid = valid;
      const TrackerCheck verdict = c.check(t, s, placed_);
      if (verdict != TrackerCheck::Gathering) {
        return verdict;
      }
    }
    return TrackerCheck::Gathering;
  }

 private slots:
  void initTestCase() {
    camera_.euler = {0.3, 0.2, -0.05};
    camera_.t_k = {1.1, 0.1, 0.3};
    exo_ = forwardKinematics(arm_, vec(placed_));
  }

  // The exoskeleton is on target, the camera sees the hand 3 cm low: the new targets lift the hand by
  // 3 cm less aim_m, and only the elbow moves (the fewest joints that get there).
  void aMeasuredErrorShiftsTheTarget() {
    TrackerCorrection c = make();
    c.beginMovement(exo_);
    const Eigen::Vector3d low(0, 0, -0.03);
    QCOMPARE(run(c, exo_ + low, true, 0.003), TrackerCheck::Correct);
    QVERIFY(std::abs(c.errorMeters() - 0.03) < 0.0007);  // 3 mm noise, averaged over 5 samples
    QCOMPARE(c.made(), 1);
    const Eigen::Vector3d moved = forwardKinematics(arm_, vec(c.correctedAngles())) - exo_;
    const Eigen::Vector3d wanted = -low * (0.03 - c.config().aim_m) / 0.03;
    QVERIFY2((moved - wanted).norm() < c.config().threshold_m - c.config().aim_m,
             qPrintable(QString("moved %1 cm up, %2 cm off the wanted shift")
                            .arg(100 * moved.z())
                            .arg(100 * (moved - wanted).norm())));
    QVERIFY(moved.z() > 0.01);
    QCOMPARE(c.correctedAngles()[0], placed_[0]);  // the shoulder stays where it is
    QVERIFY(std::abs(c.correctedAngles()[2] - placed_[2]) >= 1.0 * kDegree);
    QVERIFY(limits_.contains(vec(c.correctedAngles())));
  }

  // An error in a direction the elbow cannot produce takes the inverse kinematics of the shifted aim.
  void aSidewaysErrorUsesTheInverseKinematics() {
    TrackerCorrection c = make();
    c.beginMovement(exo_);
    const Eigen::Vector3d off(0.03, 0.02, 0.0);
    QCOMPARE(run(c, exo_ + off), TrackerCheck::Correct);
    const double e = off.norm();
    const Eigen::Vector3d aim = exo_ - off * (e - c.config().aim_m) / e;
    QVERIFY((forwardKinematics(arm_, vec(c.correctedAngles())) - aim).norm() < 1e-6);
  }

  void noCorrectionUnderTheThreshold() {
    TrackerCorrection c = make();
    c.beginMovement(exo_);
    QCOMPARE(run(c, exo_ + Eigen::Vector3d(0, 0.015, -0.015), true, 0.004), TrackerCheck::Within);
    QCOMPARE(c.made(), 0);
  }

  void noCorrectionWithoutAValidTracker() {
    TrackerCorrection c = make();
    c.beginMovement(exo_);
    QCOMPARE(run(c, exo_ + Eigen::Vector3d(0, 0, -0.05), false), TrackerCheck::TrackerLost);
    QCOMPARE(c.made(), 0);
    // A frame seen before the joints were placed, or read too late, is not used either.
    c.beginCheck(1.0);
    QCOMPARE(c.check(1.0, seen(exo_ + Eigen::Vector3d(0, 0, -0.05), 0.96), placed_), TrackerCheck::Gathering);
    QCOMPARE(c.check(2.0, seen(exo_ + Eigen::Vector3d(0, 0, -0.05), 1.5), placed_),
             TrackerCheck::TrackerLost);
  }

  // The target at the edge of the reach, the hand seen short of it: moving out would leave the workspace.
  void aCorrectionOutsideTheWorkspaceIsRefused() {
    const JointArray stretched{90 * kDegree, 0.0, 0.0};
    const Eigen::Vector3d reach = forwardKinematics(arm_, vec(stretched));
    TrackerCorrection c = make();
    c.beginMovement(reach);
    c.beginCheck(0.0);
    const Eigen::Vector3d shortOf = reach * (1.0 - 0.04 / reach.norm());  // 4 cm nearer the shoulder
    TrackerCheck verdict = TrackerCheck::Gathering;
    for (int k = 0; k < 20 && verdict == TrackerCheck::Gathering; ++k) {
      verdict = c.check(0.04 * k, seen(shortOf, 0.04 * k), stretched);
    }
    QCOMPARE(verdict, TrackerCheck::Refused);
    QCOMPARE(c.made(), 0);
  }

  // At most max_corrections per movement; each shift at most max_step_m.
  void correctionsAreBounded() {
    TrackerCorrectionConfig config;
    config.max_corrections = 1;
    TrackerCorrection c = make(config);
    c.beginMovement(exo_);
    QCOMPARE(run(c, exo_ + Eigen::Vector3d(0, 0, -0.03)), TrackerCheck::Correct);
    QCOMPARE(run(c, exo_ + Eigen::Vector3d(0, 0, -0.03)), TrackerCheck::LimitReached);
    c.beginMovement(exo_);  // the next movement may correct again
    QCOMPARE(run(c, exo_ + Eigen::Vector3d(0, 0, -0.10)), TrackerCheck::Correct);
    QVERIFY(std::abs(c.shiftMeters() - config.max_step_m) < 1e-12);
    const Eigen::Vector3d moved = forwardKinematics(arm_, vec(c.correctedAngles())) - exo_;
    QVERIFY(moved.norm() < config.max_step_m + 0.005);
  }
};

QTEST_GUILESS_MAIN(TstTrackerCorrection)
#include "tst_tracker_correction.moc"
