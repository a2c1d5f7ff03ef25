// The 12-pose kinematic calibration procedure of paper section 2.4.1 on synthetic poses: a known arm and
// tracker transform, the arm placed near each suggested pose, encoders and a 30 Hz camera with noise.
// Per pose Pending -> Recording -> Recorded | Failed (hand not seen, arm moved), redo, and the
// 9-parameter fit over the recorded poses against the true parameters.
#include "engine/kinematics/calibration_poses.h"
#include "engine/kinematics/joint_limits.h"
#include "engine/setup/pose_calibration_procedure.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace reachstim;
using reachstim::setup::PoseCalibrationProcedure;
using reachstim::setup::PoseLoading;

namespace {

using PoseState = PoseCalibrationProcedure::PoseState;

// A camera 1.3 m in front of the shoulder looking back at the user, slightly turned, tilted and rolled.
KinematicParams truth() {
  KinematicParams p;
  p.arm = {0.31, 0.36, 0.2};
  p.tracker.euler = {90 * kDegree + 0.1, 0.15, -90 * kDegree - 0.1};
  p.tracker.t_k = {1.3, 0.1, 0.2};
  return p;
}

// The arm in the exoskeleton as the tick sees it: encoder noise each tick, and the newest frame of a
// 30 Hz camera (its own noise per frame) that sees the true hand through the inverse of equation (3).
class SyntheticBedside {
 public:
  explicit SyntheticBedside(unsigned seed, double encoderNoise = 0.002, double cameraNoise = 0.002)
      : rng_(seed), encoder_(0.0, encoderNoise), camera_(0.0, cameraNoise) {}

  // The therapist puts the arm near `suggested` (within about a degree per joint).
  void placeNear(const Eigen::Vector3d& suggested) {
    std::uniform_real_distribution<double> offset(-kDegree, kDegree);
    angles_ = suggested + Eigen::Vector3d(offset(rng_), offset(rng_), offset(rng_));
  }
  void moveBy(const Eigen::Vector3d& delta) { angles_ += delta; }

  SensorFrame tick(bool handVisible = true) {
    time_ += kSamplePeriod;
    SensorFrame f;
    f.time_s = time_;
    for (int j = 0; j < 3; ++j) {
      f.angles[static_cast<std::size_t>(j)] = angles_[j] + encoder_(rng_);
    }
    f.angles_valid = true;
    const long cameraFrame = std::lround(std::floor(time_ * 30.0));
    if (cameraFrame != lastCameraFrame_) {
      lastCameraFrame_ = cameraFrame;
      const Eigen::Vector3d hand_k = truth().tracker.toTracker(forwardKinematics(truth().arm, angles_));
      cameraHand_ = hand_k + Eigen::Vector3d(camera_(rng_), camera_(rng_), camera_(rng_));
    }
    f.tracker.time_s = static_cast<double>(cameraFrame) / 30.0;
    f.tracker.hand_k = cameraHand_;
    f.tracker.valid = handVisible;
    return f;
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> encoder_, camera_;
  Eigen::Vector3d angles_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cameraHand_ = Eigen::Vector3d::Zero();
  long lastCameraFrame_ = -1;
  double time_ = 0.0;
};

// Records pose i: the arm placed near its suggestion, "record", ticks until it is no longer recording.
void recordPose(PoseCalibrationProcedure& p, SyntheticBedside& bedside, int i, bool handVisible = true) {
  bedside.placeNear(p.suggested(i));
  p.record(i);
  for (int k = 0; k < 1000 && p.state(i) == PoseState::Recording; ++k) {
    p.step(bedside.tick(handVisible));
  }
}

bool allReleasedNoCharge(const ActuatorCommand& c) {
  return c.brakes_lock == BrakeArray{false, false, false} && c.charge_uC == MuscleArray{0, 0, 0, 0};
}

}  // namespace

class TstPoseCalibrationProcedure : public QObject {
  Q_OBJECT

 private slots:
  void configureStartsEveryPosePending() {
    PoseCalibrationProcedure p;
    const auto suggested = suggestedCalibrationPoses();
    p.configure(suggested);
    QCOMPARE(p.poseCount(), 12);
    for (int i = 0; i < 12; ++i) {
      QCOMPARE(p.state(i), PoseState::Pending);
      QVERIFY(p.suggested(i) == suggested[static_cast<std::size_t>(i)]);
    }
    QCOMPARE(p.nextPending(), 0);
    QVERIFY(!p.allRecorded());
    QCOMPARE(p.recorded().size(), std::size_t(12));
  }

  void theArmIsFreeAndUnstimulatedThroughout() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::CarriedByHands);
    SyntheticBedside bedside(1);
    bedside.placeNear(p.suggested(0));
    QVERIFY(allReleasedNoCharge(p.step(bedside.tick())));  // not recording
    p.record(0);
    while (p.state(0) == PoseState::Recording) {
      QVERIFY(allReleasedNoCharge(p.step(bedside.tick())));
    }
  }

  // Ours: the brakes hold the exoskeleton while a pose records, so the arm's weight rests in its shells; the
  // average starts once the arm has settled, and nothing is stimulated. Between poses the arm is free.
  void aRestingPoseRecordsWithTheBrakesLockedAfterItSettled() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::RestingInShells, 10);
    QCOMPARE(p.loading(), PoseLoading::RestingInShells);
    SensorFrame f;
    f.angles_valid = true;
    QVERIFY(allReleasedNoCharge(p.step(f)));  // not recording: the therapist moves the arm
    p.record(0);
    Eigen::Vector3d handSum = Eigen::Vector3d::Zero();
    int ticks = 0;
    while (p.state(0) == PoseState::Recording && ticks < 100) {
      // The hand sinks into the shell during the settling ticks, then stays: only the settled hand counts.
      const bool settling = ticks < PoseCalibrationProcedure::kSettleTicks;
      f.angles = {0.5, 0.2, 1.0};
      f.tracker = {0.04 * ticks, {0.1, 0.2, settling ? 1.4 : 1.5 + 0.001 * ticks}, true};
      if (!settling) {
        handSum += f.tracker.hand_k;
      }
      const ActuatorCommand c = p.step(f);
      QVERIFY(c.brakes_lock == (BrakeArray{true, true, true}));
      QVERIFY(c.charge_uC == (MuscleArray{0, 0, 0, 0}));
      ++ticks;
    }
    QCOMPARE(p.state(0), PoseState::Recorded);
    QCOMPARE(ticks, PoseCalibrationProcedure::kSettleTicks + 10);
    QVERIFY((p.recorded()[0].hand_k - handSum / 10).norm() < 1e-12);
    QVERIFY(allReleasedNoCharge(p.step(f)));  // recorded: free again for the next pose
  }

  void aPoseIsTheMeanOfItsTicks() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::CarriedByHands, 10);
    p.record(3);
    QCOMPARE(p.state(3), PoseState::Recording);
    QCOMPARE(p.nextPending(), 0);
    Eigen::Vector3d angleSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d handSum = Eigen::Vector3d::Zero();
    for (int k = 0; k < 10; ++k) {
      QCOMPARE(p.state(3), PoseState::Recording);
      SensorFrame f;
      f.angles = {0.5 + 0.001 * k, 0.2 - 0.001 * k, 1.0};
      f.angles_valid = true;
      f.tracker = {0.04 * k, {0.1 * k, 0.2, 1.5}, true};
      angleSum += Eigen::Vector3d(f.angles[0], f.angles[1], f.angles[2]);
      handSum += f.tracker.hand_k;
      p.step(f);
    }
    QCOMPARE(p.state(3), PoseState::Recorded);
    const CalibrationPose& pose = p.recorded()[3];
    QVERIFY((pose.angles - angleSum / 10).norm() < 1e-12);
    QVERIFY((pose.hand_k - handSum / 10).norm() < 1e-12);
    QCOMPARE(p.nextPending(), 0);  // pose 0 is still to do
  }

  void twelvePosesGiveTheNineTrueParameters() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses());
    SyntheticBedside bedside(7);
    for (int i = p.nextPending(); i >= 0; i = p.nextPending()) {
      recordPose(p, bedside, i);
      QCOMPARE(p.state(i), PoseState::Recorded);
    }
    QVERIFY(p.allRecorded());
    const auto r = p.fit();
    QVERIFY2(r.ok(), r.error().c_str());
    const KinematicParams t = truth();
    const KinematicParams& f = r->params;
    QVERIFY2(std::abs(f.arm.l_u - t.arm.l_u) < 0.005, qPrintable(QString::number(f.arm.l_u)));
    QVERIFY2(std::abs(f.arm.l_f - t.arm.l_f) < 0.005, qPrintable(QString::number(f.arm.l_f)));
    QVERIFY2(std::abs(f.arm.phi_f - t.arm.phi_f) < 2 * kDegree, qPrintable(QString::number(f.arm.phi_f)));
    QVERIFY2((f.tracker.euler - t.tracker.euler).cwiseAbs().maxCoeff() < 1 * kDegree,
             qPrintable(QString::number((f.tracker.euler - t.tracker.euler).norm())));
    QVERIFY2((f.tracker.t_k - t.tracker.t_k).norm() < 0.01,
             qPrintable(QString::number((f.tracker.t_k - t.tracker.t_k).norm())));
    QVERIFY2(r->rms_m < 0.005, qPrintable(QString::number(r->rms_m)));
  }

  void aMissedHandFailsThePoseUntilItIsRedone() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses());
    SyntheticBedside bedside(2);
    for (int i = 0; i < 12; ++i) {
      recordPose(p, bedside, i, i != 4);
    }
    QCOMPARE(p.state(4), PoseState::Failed);
    QCOMPARE(p.nextPending(), 4);
    QVERIFY(!p.allRecorded());
    QVERIFY(p.fit().ok());  // 11 poses are enough
    p.redo(4);
    QCOMPARE(p.state(4), PoseState::Recording);
    recordPose(p, bedside, 4);
    QCOMPARE(p.state(4), PoseState::Recorded);
    QVERIFY(p.allRecorded());
  }

  void anArmThatMovesWhileRecordingFailsThePose() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::CarriedByHands, 25, 0.02);
    SyntheticBedside bedside(3, 0.0005);
    bedside.placeNear(p.suggested(0));
    p.record(0);
    while (p.state(0) == PoseState::Recording) {
      bedside.moveBy({0.0, 0.0, 0.002});  // 0.05 rad of elbow over one second
      p.step(bedside.tick());
    }
    QCOMPARE(p.state(0), PoseState::Failed);
    QVERIFY(p.recorded()[0].angles.isZero());  // nothing kept
    // Held still, the same pose records.
    recordPose(p, bedside, 0);
    QCOMPARE(p.state(0), PoseState::Recorded);
  }

  void aFailedRedoDropsThePoseFromTheFit() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses());
    SyntheticBedside bedside(4);
    for (int i = 0; i < 9; ++i) {
      recordPose(p, bedside, i);
    }
    QVERIFY(p.fit().ok());
    recordPose(p, bedside, 8, false);  // redone, and the tracker missed it
    QCOMPARE(p.state(8), PoseState::Failed);
    const auto r = p.fit();  // 8 usable poses left
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("at least 9") != std::string::npos, r.error().c_str());
  }

  void fewerThanNinePosesAreRefused() {
    PoseCalibrationProcedure p;
    auto five = suggestedCalibrationPoses();
    five.resize(5);
    p.configure(five);
    SyntheticBedside bedside(5);
    for (int i = 0; i < 5; ++i) {
      recordPose(p, bedside, i);
    }
    QVERIFY(p.allRecorded());
    const auto r = p.fit();
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("at least 9") != std::string::npos, r.error().c_str());
    // Nothing recorded at all.
    PoseCalibrationProcedure empty;
    empty.configure({});
    QCOMPARE(empty.nextPending(), -1);
    QVERIFY(!empty.fit().ok());
  }

  void recordingAPoseThatDoesNotExistIsIgnored() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::CarriedByHands, 5);
    SyntheticBedside bedside(6);
    p.record(-1);
    p.record(12);
    for (int k = 0; k < 20; ++k) {
      p.step(bedside.tick());
    }
    for (int i = 0; i < 12; ++i) {
      QCOMPARE(p.state(i), PoseState::Pending);
    }
  }

  void unusableReadingsDoNotCountTowardsAPose() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses(), PoseLoading::CarriedByHands, 10);
    SyntheticBedside bedside(8, 1e-9);
    bedside.placeNear(p.suggested(2));
    p.record(2);
    for (int k = 0; k < 30; ++k) {
      SensorFrame f = bedside.tick();
      if (k % 3 != 0) {
        f.angles[1] = std::numeric_limits<double>::quiet_NaN();
      }
      p.step(f);
      if (k < 27) {
        QCOMPARE(p.state(2), PoseState::Recording);  // 10 valid ticks arrive at k = 27
      }
    }
    QCOMPARE(p.state(2), PoseState::Recorded);
    QVERIFY(p.recorded()[2].angles.allFinite());
    QVERIFY(p.recorded()[2].hand_k.allFinite());
    QVERIFY((p.recorded()[2].angles - p.suggested(2)).cwiseAbs().maxCoeff() <= kDegree);
  }

  void switchingToAnotherPoseAbandonsTheFirst() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses());
    SyntheticBedside bedside(9);
    bedside.placeNear(p.suggested(2));
    p.record(2);
    for (int k = 0; k < 5; ++k) {
      p.step(bedside.tick());
    }
    recordPose(p, bedside, 5);  // the therapist moved on before pose 2 was done
    QCOMPARE(p.state(5), PoseState::Recorded);
    QCOMPARE(p.state(2), PoseState::Pending);  // abandoned: as before its recording began
    QCOMPARE(p.nextPending(), 0);
    // An abandoned redo keeps the recording it would have replaced.
    p.record(5);
    p.step(bedside.tick());
    p.record(2);
    QCOMPARE(p.state(5), PoseState::Recorded);
    QCOMPARE(p.state(2), PoseState::Recording);
  }

  void configureAgainStartsOver() {
    PoseCalibrationProcedure p;
    p.configure(suggestedCalibrationPoses());
    SyntheticBedside bedside(10);
    recordPose(p, bedside, 0);
    p.record(1);
    p.configure(suggestedCalibrationPoses());
    QCOMPARE(p.state(0), PoseState::Pending);
    QCOMPARE(p.state(1), PoseState::Pending);
    QVERIFY(p.recorded()[0].angles.isZero());
    p.step(bedside.tick());
    QCOMPARE(p.state(1), PoseState::Pending);  // the earlier "record" does not carry over
  }
};

QTEST_GUILESS_MAIN(TstPoseCalibrationProcedure)
#include "tst_pose_calibration_procedure.moc"
