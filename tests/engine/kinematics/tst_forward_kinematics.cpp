// Equations (1) and (2) of Klauer et al. 2014 against poses worked out by hand.
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/joint_limits.h"

#include <Eigen/Geometry>
#include <QtTest>

using namespace reachstim;

namespace {
constexpr double kLu = 0.30, kLf = 0.35;

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance = 1e-12) {
  return (a - b).norm() < tolerance;
}
}  // namespace

class TstForwardKinematics : public QObject {
  Q_OBJECT

 private slots:
  void rotationIsEquationTwo() {
    // R(theta, phi) = Rz(phi) Ry(-theta), built here from Eigen's axis-angle rotations.
    for (double theta : {0.0, 0.4, 1.2, -0.7}) {
      for (double phi : {0.0, 0.9, -1.3}) {
        const Eigen::Matrix3d expected = (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()))
                                             .toRotationMatrix();
        QVERIFY((rotationR(theta, phi) - expected).norm() < 1e-14);
      }
    }
    // Entry (3,1) of equation (2) is sin(theta), entry (1,2) is -sin(phi).
    QCOMPARE(rotationR(0.5, 0.0)(2, 0), std::sin(0.5));
    QCOMPARE(rotationR(0.0, 0.3)(0, 1), -std::sin(0.3));
  }

  void armHangsDownAtZeroAngles() {
    for (double phi_f : {0.0, 0.4}) {
      const ArmGeometry arm{kLu, kLf, phi_f};
      QVERIFY(near(forwardKinematics(arm, {0, 0, 0}), {0, 0, -(kLu + kLf)}));
    }
  }

  void shoulderElevationOf90DegreesPointsForward() {
    const ArmGeometry arm{kLu, kLf, 0.0};
    QVERIFY(near(forwardKinematics(arm, {90 * kDegree, 0, 0}), {kLu + kLf, 0, 0}));
    // Rotating the raised arm 90 deg horizontally (+phi_u, inward) points it along +y.
    QVERIFY(near(forwardKinematics(arm, {90 * kDegree, 90 * kDegree, 0}), {0, kLu + kLf, 0}));
  }

  void elbowOf90Degrees() {
    const ArmGeometry arm{kLu, kLf, 0.0};
    // Upper arm down, forearm forward.
    QVERIFY(near(forwardKinematics(arm, {0, 0, 90 * kDegree}), {kLf, 0, -kLu}));
    // Upper arm forward, forearm up.
    QVERIFY(near(forwardKinematics(arm, {90 * kDegree, 0, 90 * kDegree}), {kLu, 0, kLf}));
    // A humeral rotation phi_f of 90 deg turns the flexed forearm sideways (+y) instead of forward.
    const ArmGeometry rotated{kLu, kLf, 90 * kDegree};
    QVERIFY(near(forwardKinematics(rotated, {0, 0, 90 * kDegree}), {0, kLf, -kLu}));
  }

  void generalPoseByHand() {
    // theta_u 30, phi_u 45, theta_f 60 deg, phi_f 0: in the arm's vertical plane the elbow sits
    // l_u (sin 30, -cos 30) and the hand a further l_f (sin 90, -cos 90) away; the plane is turned 45 deg.
    const ArmGeometry arm{kLu, kLf, 0.0};
    const double forward = kLu * std::sin(30 * kDegree) + kLf * std::sin(90 * kDegree);
    const double up = -kLu * std::cos(30 * kDegree) - kLf * std::cos(90 * kDegree);
    const Eigen::Vector3d expected(forward * std::cos(45 * kDegree), forward * std::sin(45 * kDegree), up);
    QVERIFY(near(forwardKinematics(arm, {30 * kDegree, 45 * kDegree, 60 * kDegree}), expected));
  }

  void jacobianMatchesFiniteDifferences() {
    const ArmGeometry arm{0.31, 0.36, 0.25};
    const double h = 1e-6;
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.3, -0.4, 1.1), Eigen::Vector3d(1.4, 0.9, 0.2)}) {
      const Eigen::Matrix3d j = forwardKinematicsJacobian(arm, q);
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d dq = h * Eigen::Vector3d::Unit(c);
        const Eigen::Vector3d fd =
            (forwardKinematics(arm, q + dq) - forwardKinematics(arm, q - dq)) / (2 * h);
        QVERIFY2((j.col(c) - fd).norm() < 1e-8, qPrintable(QString("column %1").arg(c)));
      }
    }
  }

  void defaultJointLimitsAreTheDocumentedOnes() {
    const JointLimits limits;
    QVERIFY(near(limits.lower / kDegree, {0, -60, 0}, 1e-9));
    QVERIFY(near(limits.upper / kDegree, {120, 90, 150}, 1e-9));
    QVERIFY(limits.contains({0, 0, 0}));
    QVERIFY(!limits.contains({0, -61 * kDegree, 0}));
    QVERIFY(near(limits.clamp({-1, 2, 3}), {0, 90 * kDegree, 150 * kDegree}));
  }
};

QTEST_GUILESS_MAIN(TstForwardKinematics)
#include "tst_forward_kinematics.moc"
