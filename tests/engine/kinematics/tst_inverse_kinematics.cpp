// The inverse kinematics: round trips over the workspace and clear refusals outside it.
#include "engine/kinematics/inverse_kinematics.h"

#include <QRegularExpression>
#include <QtTest>

using namespace reachstim;

namespace {
constexpr double kLu = 0.30, kLf = 0.35;

// The distance "target is X cm outside ..." quoted in an IK error, in cm (-1 when absent).
double quotedCentimetres(const std::string& message) {
  const auto match = QRegularExpression("target is ([0-9.]+) cm").match(QString::fromStdString(message));
  return match.hasMatch() ? match.captured(1).toDouble() : -1.0;
}
}  // namespace

class TstInverseKinematics : public QObject {
  Q_OBJECT

 private slots:
  void roundTripOverTheWorkspace() {
    const JointLimits limits;
    for (double phi_f : {0.0, 0.2, -0.35}) {
      const ArmGeometry arm{kLu, kLf, phi_f};
      int angleMismatches = 0, count = 0;
      double worstPosition = 0.0;
      // 13 x 16 x 16 grid including every limit.
      for (int i = 0; i <= 12; ++i) {
        for (int j = 0; j <= 15; ++j) {
          for (int k = 0; k <= 15; ++k) {
            const Eigen::Vector3d fraction(i / 12.0, j / 15.0, k / 15.0);
            const Eigen::Vector3d angles =
                limits.lower + (limits.upper - limits.lower).cwiseProduct(fraction);
            const Eigen::Vector3d target = forwardKinematics(arm, angles);
            const auto solved = inverseKinematics(arm, target, limits);
            QVERIFY2(solved.ok(), solved.error().c_str());
            QVERIFY(limits.contains(*solved, 0.0));
            QVERIFY(solved->z() >= 0.0 && solved->z() <= std::numbers::pi);
            worstPosition = std::max(worstPosition, (forwardKinematics(arm, *solved) - target).norm());
            // With the upper arm hanging and the elbow straight phi_u does not move the hand.
            const bool phiFree = i == 0 && k == 0;
            // The paper's uniqueness (phi_f fixed, theta_f in [0, pi]) holds inside the limits for
            // phi_f = 0; with phi_f != 0 a flexed elbow can leave two shoulder solutions, and the one
            // nearer the current angles is then the one asked for.
            const auto nearest = inverseKinematicsNearest(arm, target, angles, limits);
            QVERIFY2(nearest.ok(), nearest.error().c_str());
            if (!phiFree && ((phi_f == 0.0 ? *solved : *nearest) - angles).norm() > 1e-6) {
              ++angleMismatches;
            }
            ++count;
          }
        }
      }
      QVERIFY2(worstPosition < 1e-9, qPrintable(QString("worst %1 m").arg(worstPosition)));
      QCOMPARE(angleMismatches, 0);
      QCOMPARE(count, 13 * 16 * 16);
    }
  }

  void straightDownLeavesPhiInsideItsRange() {
    const auto solved = inverseKinematics({kLu, kLf, 0.1}, {0, 0, -(kLu + kLf)});
    QVERIFY2(solved.ok(), solved.error().c_str());
    QVERIFY((*solved - Eigen::Vector3d::Zero()).norm() < 1e-12);
  }

  void tooFarSaysByHowMuch() {
    // Straight forward 1 m: 35 cm beyond the 0.65 m reach (the straight arm forward is inside the limits).
    const auto r = inverseKinematics({kLu, kLf, 0.0}, {1.0, 0, 0});
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("too far") != std::string::npos, r.error().c_str());
    QCOMPARE(quotedCentimetres(r.error()), 35.0);
  }

  void tooCloseSaysByHowMuch() {
    // The elbow limit of 150 deg keeps the hand sqrt(l_u^2 + l_f^2 + 2 l_u l_f cos 150deg) = 0.17502 m away.
    const double reachMin = std::sqrt(kLu * kLu + kLf * kLf + 2 * kLu * kLf * std::cos(150 * kDegree));
    QVERIFY(std::abs(reachMin - 0.17502) < 1e-5);
    const ArmGeometry arm{kLu, kLf, 0.0};
    // Aim along the direction of a reachable hand position with the elbow at its limit.
    const Eigen::Vector3d direction =
        forwardKinematics(arm, {45 * kDegree, 10 * kDegree, 150 * kDegree}).normalized();
    QVERIFY(inverseKinematics(arm, reachMin * direction).ok());
    const auto r = inverseKinematics(arm, 0.05 * direction);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("too close") != std::string::npos, r.error().c_str());
    QCOMPARE(quotedCentimetres(r.error()), 12.5);
  }

  void outsideJointRangeNamesTheJointAndTheDistance() {
    // Behind and outside the right shoulder: within reach, but phi_u would have to be about -135 deg.
    const ArmGeometry arm{kLu, kLf, 0.0};
    const JointLimits limits;
    const Eigen::Vector3d target(-0.3, -0.3, 0.0);
    const auto r = inverseKinematics(arm, target, limits);
    QVERIFY(!r.ok());
    QVERIFY2(r.error().find("outside the joint range") != std::string::npos, r.error().c_str());
    QVERIFY2(r.error().find("phi_u") != std::string::npos, r.error().c_str());
    // The quoted distance agrees with a brute-force search over a 1 deg grid of the limits.
    double gridBest = 1e9;
    for (double tu = limits.lower[0]; tu <= limits.upper[0] + 1e-9; tu += kDegree) {
      for (double pu = limits.lower[1]; pu <= limits.upper[1] + 1e-9; pu += kDegree) {
        for (double tf = limits.lower[2]; tf <= limits.upper[2] + 1e-9; tf += kDegree) {
          gridBest = std::min(gridBest, (forwardKinematics(arm, {tu, pu, tf}) - target).norm());
        }
      }
    }
    const double quoted = quotedCentimetres(r.error());
    QVERIFY2(quoted <= 100 * gridBest + 0.051 && quoted >= 100 * gridBest - 1.0,
             qPrintable(QString("quoted %1 cm, grid %2 cm").arg(quoted).arg(100 * gridBest)));
    QVERIFY(limits.contains(closestReachableAngles(arm, target, limits)));
  }

  void closestReachableOfAReachableTargetIsTheTarget() {
    const ArmGeometry arm{kLu, kLf, 0.15};
    const Eigen::Vector3d target = forwardKinematics(arm, {1.0, 0.3, 0.8});
    QVERIFY((forwardKinematics(arm, closestReachableAngles(arm, target)) - target).norm() < 1e-6);
  }

  void badInputIsRefused() {
    QVERIFY(!inverseKinematics({kLu, kLf, 0}, {std::nan(""), 0, 0}).ok());
    QVERIFY(!inverseKinematics({0.0, kLf, 0}, {0.3, 0, 0}).ok());
    QVERIFY(!inverseKinematics({kLu, -0.1, 0}, {0.3, 0, 0}).ok());
    JointLimits inverted;
    inverted.lower[1] = 1.0;
    inverted.upper[1] = -1.0;
    QVERIFY(!inverseKinematics({kLu, kLf, 0}, {0.3, 0, -0.3}, inverted).ok());
  }
};

QTEST_GUILESS_MAIN(TstInverseKinematics)
#include "tst_inverse_kinematics.moc"
