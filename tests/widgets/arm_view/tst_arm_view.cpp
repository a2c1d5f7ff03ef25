// ArmView paints without crashing for ordinary and edge poses (limits, non-finite angles, degenerate
// and absurd geometry, far targets, tiny widgets), draws the hand where the kinematics put it and the
// target where it is, in both views, and no hand for a pose it cannot know.
#include "widgets/arm_view/arm_view.h"

#include <QtTest>

#include <algorithm>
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

bool isHand(const QColor& c) {  // the hand's orange
  return c.red() > 200 && c.green() > 130 && c.green() < 190 && c.blue() < 100;
}

bool isTarget(const QColor& c) {  // the target's red
  return c.red() > 170 && c.green() < 100 && c.blue() < 70;
}

// Pixels of the hand's orange in the picture.
int handPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      n += isHand(image.pixelColor(x, y)) ? 1 : 0;
    }
  }
  return n;
}

// Where a point of the global frame must appear in each of the two panels, worked out from the layout the
// view promises: two panels side by side (or stacked when taller than wide), the shoulder at each panel's
// centre, the whole reach l_u + l_f within 1/2.2 of the panel; top view forward up and left left, side
// view forward right and up up.
struct Expected {
  QPointF top, side;
};

Expected whereShown(const QSize& size, const Eigen::Vector3d& p, double reach) {
  const QRectF all = QRectF(QPointF(0, 0), QSizeF(size)).adjusted(4, 4, -4, -4);
  const bool sideBySide = size.width() >= size.height();
  const QRectF first = sideBySide ? QRectF(all.left(), all.top(), all.width() / 2 - 2, all.height())
                                  : QRectF(all.left(), all.top(), all.width(), all.height() / 2 - 2);
  const QRectF second =
      sideBySide ? first.translated(all.width() / 2 + 2, 0) : first.translated(0, all.height() / 2 + 2);
  auto place = [&](const QRectF& panel, bool top) {
    const QRectF inner = panel.adjusted(4, 18, -4, -4);
    const double scale = std::min(inner.width(), inner.height()) / (2.2 * reach);
    const QPointF c = inner.center();
    return top ? QPointF(c.x() - p.y() * scale, c.y() - p.x() * scale)
               : QPointF(c.x() + p.x() * scale, c.y() - p.z() * scale);
  };
  return {place(first, true), place(second, false)};
}

// Centre of the pixels that `is` picks within `radius` px of `around`; (-1, -1) when there are none.
template <typename Pick>
QPointF centreNear(const QImage& image, QPointF around, double radius, Pick is, int* count = nullptr) {
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (std::hypot(x + 0.5 - around.x(), y + 0.5 - around.y()) <= radius && is(image.pixelColor(x, y))) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
      }
    }
  }
  if (count) {
    *count = n;
  }
  return n > 0 ? QPointF(sx / n, sy / n) : QPointF(-1, -1);
}

double distance(QPointF a, QPointF b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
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
    const Eigen::Vector3d target(0.4, 0.1, -0.2);
    const ArmGeometry geometry;  // the view's default: 0.30 + 0.35 m
    const Eigen::Vector3d hand =
        reachstim::forwardKinematics(geometry, Eigen::Vector3d(theta_u, phi_u, theta_f));
    const bool validPose = hand.allFinite();
    ArmView view;
    view.setAngles(JointArray{theta_u, phi_u, theta_f});
    view.setTarget(target);
    for (QSize size : {QSize(520, 280), QSize(200, 500), QSize(30, 30), QSize(1, 1), QSize(0, 0)}) {
      view.resize(size);
      const QImage image = view.grab().toImage();
      QCOMPARE(image.size(), size.expandedTo(QSize(0, 0)));
      if (size.width() < 200) {
        continue;  // too small for a picture: only painted without a crash
      }
      const Expected t = whereShown(size, target, geometry.l_u + geometry.l_f);
      for (QPointF at : {t.top, t.side}) {  // the target's circle and cross, in both views
        int n = 0;
        centreNear(image, at, 13, isTarget, &n);
        QVERIFY2(n > 30, qPrintable(QString("%1 target pixels at (%2, %3)").arg(n).arg(at.x()).arg(at.y())));
      }
      if (!validPose) {
        QCOMPARE(handPixels(image), 0);  // "no pose" instead of a guess
        continue;
      }
      const Expected h = whereShown(size, hand, geometry.l_u + geometry.l_f);
      for (QPointF at : {h.top, h.side}) {  // the hand's disc, centred where the kinematics put it
        int n = 0;
        const QPointF seen = centreNear(image, at, 20, isHand, &n);
        QVERIFY2(n > 50 && distance(seen, at) < 2.5,
                 qPrintable(QString("%1 hand pixels centred at (%2, %3), expected (%4, %5)")
                                .arg(n)
                                .arg(seen.x())
                                .arg(seen.y())
                                .arg(at.x())
                                .arg(at.y())));
      }
    }
    // Without a target nothing red is left (the dashed line to it goes too).
    view.clearTarget();
    view.resize(520, 280);
    const QImage cleared = view.grab().toImage();
    const Expected t = whereShown(QSize(520, 280), target, geometry.l_u + geometry.l_f);
    int n = -1;
    centreNear(cleared, t.top, 600, isTarget, &n);
    QCOMPARE(n, 0);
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
