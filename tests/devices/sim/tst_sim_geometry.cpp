// The MJCF realises exactly equation (1)-(2) of Klauer et al. 2014, the tracker frame follows the
// engine's equation (3) convention, and the analytic gravity torques match MuJoCo's.
#include "devices/sim/hand_kinematics.h"
#include "devices/sim/tracker_model.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/tracker_transform.h"
#include "sim_test_support.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

namespace {

// Equation (2) written out element by element, as printed in the paper.
Eigen::Matrix3d paperR(double t, double p) {
  Eigen::Matrix3d r;
  r << std::cos(p) * std::cos(t), -std::sin(p), -std::sin(t) * std::cos(p),  //
      std::cos(t) * std::sin(p), std::cos(p), -std::sin(p) * std::sin(t),    //
      std::sin(t), 0.0, std::cos(t);
  return r;
}

// Equation (1).
Eigen::Vector3d paperHand(const JointArray& q, double lu, double lf, double phi_f) {
  const Eigen::Matrix3d ru = paperR(q[0], q[1]);
  return -(lu * ru + lf * ru * paperR(q[2], phi_f)) * Eigen::Vector3d(0, 0, 1);
}

std::vector<JointArray> poseGrid() {
  std::vector<JointArray> poses;
  for (double tu : {-5.0, 0.0, 30.0, 75.0, 110.0}) {
    for (double pu : {-50.0, 0.0, 40.0, 85.0}) {
      for (double tf : {0.0, 45.0, 90.0, 140.0}) {
        poses.push_back({tu * kDeg, pu * kDeg, tf * kDeg});
      }
    }
  }
  return poses;
}

}  // namespace

class TstSimGeometry : public QObject {
  Q_OBJECT
 private slots:
  void mujocoMarkerFollowsEquationOne() {
    for (const SubjectParams& s : cohortS1toS5()) {
      auto vp = makePatient(s);
      QVERIFY(vp);
      for (const JointArray& q : poseGrid()) {
        vp->setPose(q);
        const Eigen::Vector3d mujoco = vp->dynamics().markerPositionFromMujoco();
        const Eigen::Vector3d paper =
            paperHand(q, s.upper_arm_length_m, s.forearm_length_m, s.humeral_rotation_rad);
        QVERIFY2((mujoco - paper).norm() < 1e-9, qPrintable(QString("%1 at %2 %3 %4: %5 mm")
                                                                .arg(s.name.c_str())
                                                                .arg(q[0])
                                                                .arg(q[1])
                                                                .arg(q[2])
                                                                .arg((mujoco - paper).norm() * 1e3)));
        QVERIFY((vp->rigidHandGlobal() - paper).norm() < 1e-12);
      }
    }
  }

  void axesMeanWhatThePaperSays() {
    const SubjectParams s = preset("S1");
    const double lu = s.upper_arm_length_m, lf = s.forearm_length_m;
    const auto hand = [&](double tu, double pu, double tf) {
      return rigidHandPosition({tu * kDeg, pu * kDeg, tf * kDeg}, lu, lf, s.humeral_rotation_rad);
    };
    QVERIFY((hand(0, 0, 0) - Eigen::Vector3d(0, 0, -(lu + lf))).norm() < 1e-12);  // hanging down
    QVERIFY((hand(90, 0, 0) - Eigen::Vector3d(lu + lf, 0, 0)).norm() < 1e-12);    // pointing forward
    QVERIFY(hand(90, 30, 0).y() > 0.3);                                           // +phi_u: inward (+y)
    QVERIFY(hand(0, 0, 90).x() > 0.9 * lf);  // elbow flexion with the arm down: forearm forward
  }

  void matchesEngineForwardKinematicsAndTrackerConvention() {
    const SubjectParams s = preset("S3");
    const ArmGeometry arm{s.upper_arm_length_m, s.forearm_length_m, s.humeral_rotation_rad};
    for (const JointArray& q : poseGrid()) {
      const Eigen::Vector3d engine = forwardKinematics(arm, Eigen::Vector3d(q[0], q[1], q[2]));
      QVERIFY((engine - rigidHandPosition(q, arm.l_u, arm.l_f, arm.phi_f)).norm() < 1e-12);
    }
    TrackerTransform tracker;
    tracker.euler = s.tracker_euler_rad;
    tracker.t_k = s.tracker_translation_m;
    QVERIFY((tracker.rotation() - trackerRotation(s.tracker_euler_rad)).norm() < 1e-12);
    // The camera looks back at the user (optical axis z_k towards -x_g) and down at the table.
    const Eigen::Vector3d optical_axis = tracker.rotation().col(2);
    QVERIFY(optical_axis.x() < -0.8);
    QVERIFY(optical_axis.z() < -0.1);
  }

  void analyticGravityMatchesMujoco() {
    for (const SubjectParams& s : cohortS1toS5()) {
      auto vp = makePatient(s);
      QVERIFY(vp);
      const ArmInertia& inertia = vp->dynamics().inertia();
      for (const JointArray& q : poseGrid()) {
        vp->setPose(q);
        const Eigen::Vector3d mujoco = vp->dynamics().gravityFromMujoco();
        const JointArray analytic = gravityTorque(inertia.upper, inertia.fore, s, q);
        for (std::size_t j = 0; j < kJointCount; ++j) {
          QVERIFY2(std::abs(mujoco[j] - analytic[j]) < 1e-9,
                   qPrintable(QString("joint %1: %2 vs %3").arg(j).arg(mujoco[j]).arg(analytic[j])));
        }
      }
    }
  }

  void segmentsScaleWithBody() {
    const ArmInertia small = armInertia(preset("S2"));  // 60 kg, 1.65 m, female
    const ArmInertia large = armInertia(preset("S5"));  // 90 kg, 1.86 m, male
    QVERIFY(large.upper_human.mass_kg > 1.4 * small.upper_human.mass_kg);
    QVERIFY(large.fore.inertia_transverse > small.fore.inertia_transverse);
    // Winter: upper arm 2.8 % of body mass (S5 male, 90 kg -> 2.52 kg).
    QCOMPARE(large.upper_human.mass_kg, 0.028 * 90.0);
  }

  void deflectionIsWhatTheRigidModelMisses() {
    SubjectParams s = preset("S5");
    auto vp = makePatient(s);
    QVERIFY(vp);
    vp->setPose({90 * kDeg, 0, 0});  // arm horizontal: largest load
    const double horizontal = (vp->trueHandGlobal() - vp->rigidHandGlobal()).norm();
    // Sag, twist, play (VIRTUAL_PATIENT.md 4.2), droop and rise together: measured 7.6 cm for S5.
    QVERIFY2(horizontal > 0.005 && horizontal < 0.09, qPrintable(QString::number(horizontal)));
    s.deflection = {0, 0, 0, 0, 0, 0.07};
    auto rigid = makePatient(s);
    QVERIFY(rigid);
    rigid->setPose({90 * kDeg, 0, 0});
    QVERIFY((rigid->trueHandGlobal() - rigid->rigidHandGlobal()).norm() < 1e-12);
  }

  // Paper section 4: the calibration poses are placed by hand, with no loading of the exoskeleton by the
  // arm's weight. While the therapist's hands hold the arm the weight's sag, twist and play are gone; in
  // use they are back (VIRTUAL_PATIENT.md 4.2).
  void theHandsCarryTheArmsWeightDuringTheSetUp() {
    const SubjectParams s = preset("S5");
    auto vp = makePatient(s);
    QVERIFY(vp);
    const JointArray pose{90 * kDeg, 0, 0};
    vp->setPose(pose);
    const Eigen::Vector3d loaded = vp->trueHandGlobal();
    vp->guideTo(pose, 0.5);
    const Eigen::Vector3d held = vp->trueHandGlobal();
    const ArmInertia inertia = armInertia(s);
    QVERIFY((held - deflectedHandPosition(s, inertia, pose, {}, 0.0)).norm() < 1e-12);
    QVERIFY((loaded - deflectedHandPosition(s, inertia, pose, {}, 1.0)).norm() < 1e-12);
    // The weight pulls the hand down: by the play (1-2.5 deg) and the sag, 0.6 m from the shoulder.
    qInfo("S5, arm horizontal: the weight lowers the hand by %.1f cm", (held.z() - loaded.z()) * 100);
    QVERIFY(held.z() - loaded.z() > 0.01);
    QVERIFY((held - loaded).norm() < 0.06);
  }

  // The soft tissue's play: a load pushes the arm to its side of the shell, by at most the play.
  void theMusclesPushTheArmInsideTheShells() {
    SubjectParams s = preset("S2");
    s.deflection.shoulder_sag_rad_per_Nm = 0.0;  // the play alone
    const ArmInertia inertia = armInertia(s);
    const JointArray pose{60 * kDeg, 0.3, 80 * kDeg};
    const auto hand = [&](double rotation_Nm) {
      return deflectedHandPosition(s, inertia, pose, {0.0, rotation_Nm, 0.0}, 0.0);
    };
    const double play = s.deflection.play_rad[index(Joint::ShoulderRotation)];
    QVERIFY(play >= kRotationPlayMinDeg * kDeg && play <= kRotationPlayMaxDeg * kDeg);
    // Pushed one way and then the other the arm turns by twice the play about the vertical axis: a chord
    // of 2 r sin(play), r the hand's distance from that axis.
    const Eigen::Vector3d centre = hand(0.0);
    const double radius = std::hypot(centre.x(), centre.y());
    const double sideways = (hand(5.0) - hand(-5.0)).norm();
    QVERIFY2(std::abs(sideways - 2.0 * radius * std::sin(play * std::tanh(10.0))) < 1e-3,
             qPrintable(QString::number(sideways)));
    QVERIFY((hand(0.01) - centre).norm() < 0.02 * sideways);  // a light touch takes up little of it
  }
};

QTEST_GUILESS_MAIN(TstSimGeometry)
#include "tst_sim_geometry.moc"
