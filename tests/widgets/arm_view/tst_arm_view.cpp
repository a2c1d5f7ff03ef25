// ArmView paints without crashing for ordinary and edge poses (limits, non-finite angles, degenerate
// and absurd geometry, far targets, tiny widgets), and draws the hand where the kinematics put it.
#include "widgets/arm_view/arm_view.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>

using reachstim::ArmGeometry;
using reachstim::ArmView;
using reachstim::JointArray;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Pixels of the hand's orange in the picture.
int handPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += (c.red() > 200 && c.green() > 130 && c.green() < 190 && c.blue() < 100) ? 1 : 0;
    }
  }
  return n;
}

}  // namespace

class TstArmView : public QObject {
  Q_OBJECT
 private slots:
  void paintsEdgePoses_data() {
    QTest::addColumn<double>("theta_u");
    QTest::addColumn<double>("phi_u");
    QTest::addColumn<double>("theta_f");
    QTest::newRow("hanging") << 0.0 << 0.0 << 0.0;
    QTest::newRow("reaching forward") << kPi / 2 << 0.0 << 0.0;
    QTest::newRow("hand at mouth") << 0.3 << 0.6 << 2.4;
    QTest::newRow("overhead") << kPi << kPi << kPi;
    QTest::newRow("huge angles") << 1e6 << -1e6 << 1e9;
    QTest::newRow("nan") << kNaN << 0.0 << 0.0;
    QTest::newRow("inf") << 0.0 << kInf << 0.0;
  }
  void paintsEdgePoses() {
    QFETCH(double, theta_u);
    QFETCH(double, phi_u);
    QFETCH(double, theta_f);
    ArmView view;
    view.setAngles(JointArray{theta_u, phi_u, theta_f});
    view.setTarget(Eigen::Vector3d(0.4, 0.1, -0.2));
    for (QSize size : {QSize(520, 280), QSize(200, 500), QSize(30, 30), QSize(1, 1), QSize(0, 0)}) {
      view.resize(size);
      const QImage image = view.grab().toImage();
      QCOMPARE(image.size(), size.expandedTo(QSize(0, 0)));
    }
  }

  void paintsEdgeGeometryAndTargets() {
    ArmView view;
    view.resize(400, 200);
    for (ArmGeometry g : {ArmGeometry{0.0, 0.0, 0.0}, ArmGeometry{-0.3, 0.35, 0.0},
                          ArmGeometry{1e300, 1e300, 0.0}, ArmGeometry{kNaN, 0.35, kInf}}) {
      view.setArmGeometry(g);
      for (Eigen::Vector3d t : {Eigen::Vector3d(100.0, -100.0, 50.0), Eigen::Vector3d(kNaN, 0, 0),
                                Eigen::Vector3d(1e300, -1e300, 1e300)}) {
        view.setTarget(t);
        QVERIFY(!view.grab().toImage().isNull());
      }
    }
    view.clearTarget();
    QVERIFY(!view.grab().toImage().isNull());
  }

  void drawsTheHandOnlyForAValidPose() {
    ArmView view;
    view.resize(520, 280);
    view.setAngles(JointArray{kPi / 2, 0.0, 0.5});
    QVERIFY(handPixels(view.grab().toImage()) > 50);  // in both views
    view.setAngles(JointArray{kNaN, 0.0, 0.0});
    QCOMPARE(handPixels(view.grab().toImage()), 0);  // "no pose" instead of a guess
  }

  void topViewFollowsTheShoulderRotation() {
    // Arm forward, then rotated inward by +phi_u: in the top view (forward up, left left) the hand moves
    // to the left half of the panel.
    ArmView view;
    view.resize(520, 280);
    auto handCentreX = [&view](double phi_u) {
      view.setAngles(JointArray{kPi / 2, phi_u, 0.0});
      const QImage image = view.grab().toImage();
      double sum = 0;
      int n = 0;
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width() / 2; ++x) {  // the top view is the left panel
          const QColor c = image.pixelColor(x, y);
          if (c.red() > 200 && c.green() > 130 && c.green() < 190 && c.blue() < 100) {
            sum += x;
            ++n;
          }
        }
      }
      return n > 0 ? sum / n : -1.0;
    };
    const double straight = handCentreX(0.0);
    const double rotated = handCentreX(0.8);
    QVERIFY(straight > 0);
    QVERIFY(rotated > 0);
    QVERIFY(rotated < straight - 20);
  }
};

QTEST_MAIN(TstArmView)
#include "tst_arm_view.moc"
