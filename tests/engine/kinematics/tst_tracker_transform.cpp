// Equation (3) and the Z-Y-X Euler convention documented in tracker_transform.h.
#include "engine/kinematics/tracker_transform.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <numbers>

using namespace reachstim;

namespace {
constexpr double kHalfPi = std::numbers::pi / 2;

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance = 1e-12) {
  return (a - b).norm() < tolerance;
}
}  // namespace

class TstTrackerTransform : public QObject {
  Q_OBJECT

 private slots:
  void conventionIsZYX() {
    const TrackerTransform t{{0.7, -0.4, 1.9}, {0, 0, 0}};
    const Eigen::Matrix3d expected =
        (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(1.9, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    QVERIFY((t.rotation() - expected).norm() < 1e-14);
  }

  void singleAnglesTurnTheAxesAsDocumented() {
    // phi about z: tracker x -> global y. theta about y: tracker x -> global -z. psi about x: y -> z.
    QVERIFY(near(TrackerTransform{{kHalfPi, 0, 0}, {0, 0, 0}}.toGlobal({1, 0, 0}), {0, 1, 0}));
    QVERIFY(near(TrackerTransform{{0, kHalfPi, 0}, {0, 0, 0}}.toGlobal({1, 0, 0}), {0, 0, -1}));
    QVERIFY(near(TrackerTransform{{0, 0, kHalfPi}, {0, 0, 0}}.toGlobal({0, 1, 0}), {0, 0, 1}));
    // t_k is where the tracker's origin lies in the global frame.
    QVERIFY(near(TrackerTransform{{0.3, 0.2, 0.1}, {1.2, -0.1, 0.4}}.toGlobal({0, 0, 0}), {1.2, -0.1, 0.4}));
  }

  void roundTrip() {
    const TrackerTransform t{{1.6, 0.15, -1.7}, {1.3, 0.1, 0.2}};
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.4, -0.2, 1.5), Eigen::Vector3d(-1, 2, 0.3)}) {
      QVERIFY(near(t.toTracker(t.toGlobal(p)), p));
      QVERIFY(near(t.toGlobal(t.toTracker(p)), p));
    }
  }

  void fromRotationRecoversTheAngles() {
    for (const Eigen::Vector3d& e : {Eigen::Vector3d(0.3, 0.2, -0.1), Eigen::Vector3d(-2.9, 1.4, 3.0),
                                     Eigen::Vector3d(1.6, -1.2, -1.7)}) {
      const TrackerTransform t = fromRotation(TrackerTransform{e, {0, 0, 0}}.rotation(), {1, 2, 3});
      QVERIFY(near(t.euler, e, 1e-12));
      QVERIFY(near(t.t_k, {1, 2, 3}));
    }
    // theta outside [-90, 90] deg comes back as the equivalent in-range triple.
    const TrackerTransform wide{{0.5, 2.0, 0.3}, {0, 0, 0}};
    const TrackerTransform back = fromRotation(wide.rotation(), {0, 0, 0});
    QVERIFY(std::abs(back.euler[1]) <= kHalfPi);
    QVERIFY((back.rotation() - wide.rotation()).norm() < 1e-12);
    // At gimbal lock (theta = 90 deg) the rotation is still reproduced.
    const TrackerTransform locked{{0.4, kHalfPi, 0.9}, {0, 0, 0}};
    QVERIFY((fromRotation(locked.rotation(), {0, 0, 0}).rotation() - locked.rotation()).norm() < 1e-9);
  }

  void derivativesMatchFiniteDifferences() {
    const double a = 0.8, h = 1e-6;
    QVERIFY((rotationXDerivative(a) - (rotationX(a + h) - rotationX(a - h)) / (2 * h)).norm() < 1e-9);
    QVERIFY((rotationYDerivative(a) - (rotationY(a + h) - rotationY(a - h)) / (2 * h)).norm() < 1e-9);
    QVERIFY((rotationZDerivative(a) - (rotationZ(a + h) - rotationZ(a - h)) / (2 * h)).norm() < 1e-9);
  }
};

QTEST_GUILESS_MAIN(TstTrackerTransform)
#include "tst_tracker_transform.moc"
