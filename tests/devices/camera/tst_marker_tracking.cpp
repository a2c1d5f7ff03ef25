// The marker tracker on frames rendered with known ball centres (tools/marker_scene): accuracy against
// the truth, hidden markers, holes in the depth, two markers at once, the largest blob, red's hue wrap,
// and no position carried over from an earlier frame.
#include "devices/camera/camera_files.h"
#include "devices/camera/marker_tracking.h"
#include "tools/marker_scene/marker_scene.h"

#include <Eigen/Geometry>
#include <QtTest>

using namespace reachstim;
using namespace reachstim::camera;
using marker_scene::Ball;
using marker_scene::Scene;

namespace {

const CameraIntrinsics kKinect{};  // fx = fy = 525, cx = 319.5, cy = 239.5, mm

MarkerSpec spec(const std::string& name) {
  for (const MarkerSpec& m : defaultMarkers()) {
    if (m.name == name) {
      return m;
    }
  }
  return {};
}

Ball ball(const std::string& name, const Eigen::Vector3d& centre) {
  return Ball{name, centre, spec(name).radius_m, marker_scene::markerColour(name)};
}

std::vector<MarkerObservation> trackScene(const Scene& scene, const std::vector<MarkerSpec>& markers) {
  const CameraFrame frame = marker_scene::render(scene, kKinect);
  MarkerTracker tracker(kKinect, markers);
  return tracker.track(frame.rgb, frame.depth);
}

// The pixel rectangle around ball b's image, grown by `margin` pixels.
cv::Rect imageOf(const Ball& b, int margin = 2) {
  const double u = kKinect.fx * b.centre_k.x() / b.centre_k.z() + kKinect.cx;
  const double v = kKinect.fy * b.centre_k.y() / b.centre_k.z() + kKinect.cy;
  const int r = static_cast<int>(std::ceil(kKinect.fx * b.radius_m / b.centre_k.z())) + margin;
  return {static_cast<int>(u) - r, static_cast<int>(v) - r, 2 * r + 1, 2 * r + 1};
}

}  // namespace

class TstMarkerTracking : public QObject {
  Q_OBJECT

 private slots:
  void deprojectionIsThePinholeModel() {
    // (400 - 319.5) / 525 = 0.153333..., (300 - 239.5) / 525 = 0.115238... at Z = 1 m.
    const Eigen::Vector3d p = deproject(400, 300, 1.0, kKinect);
    QVERIFY(std::abs(p.x() - 0.1533333) < 1e-6);
    QVERIFY(std::abs(p.y() - 0.1152381) < 1e-6);
    QCOMPARE(p.z(), 1.0);
    // Twice as far, twice the offsets.
    QVERIFY((deproject(400, 300, 2.0, kKinect) - 2 * p).norm() < 1e-12);
  }

  void theRadiusIsAddedAlongTheViewingRay() {
    QVERIFY((centreBehindSurface({0, 0, 1}, 0.02) - Eigen::Vector3d(0, 0, 1.02)).norm() < 1e-12);
    const Eigen::Vector3d surface(0.3, -0.4, 1.2);
    const Eigen::Vector3d centre = centreBehindSurface(surface, 0.05);
    QVERIFY(std::abs(centre.norm() - surface.norm() - 0.05) < 1e-12);
    QVERIFY(centre.normalized().cross(surface.normalized()).norm() < 1e-12);  // the same ray
  }

  void aBallIsFoundWithinMillimetresAcrossTheImage() {
    // A grid over the workspace: near and far, left, right, up and down. The median depth of a ball's
    // visible cap lies about r (1 - sqrt(1/2)) = 0.29 r in front of where its nearest point is, so the
    // centre comes out that much too far along the ray (docs/CAMERA_TRACKER.md "Accuracy"); across it
    // the error is the centroid's, under 2 mm.
    const double r = spec("hand").radius_m;
    double worst_m = 0.0;
    for (double z : {0.6, 0.9, 1.3}) {
      for (double x : {-0.25, 0.0, 0.2}) {
        for (double y : {-0.15, 0.05, 0.2}) {
          Scene scene;
          const Eigen::Vector3d truth(x * z, y * z, z);
          scene.balls = {ball("hand", truth)};
          const MarkerObservation seen = trackScene(scene, {spec("hand")}).front();
          QVERIFY2(seen.valid, qPrintable(QString("ball at z = %1 not found").arg(z)));
          const Eigen::Vector3d ray = truth.normalized();
          const Eigen::Vector3d error = seen.position_k - truth;
          const double along = error.dot(ray);
          const double across = (error - along * ray).norm();
          QVERIFY2(along > 0.15 * r && along < 0.45 * r,
                   qPrintable(QString("along the ray %1 m").arg(along)));
          QVERIFY2(across < 0.002, qPrintable(QString("across the ray %1 m").arg(across)));
          worst_m = std::max(worst_m, error.norm());
        }
      }
    }
    qInfo("worst error over 27 positions: %.1f mm", worst_m * 1000);
    QVERIFY(worst_m < 0.012);
  }

  void twoMarkersAreTrackedEachByItsColour() {
    Scene scene;
    const Eigen::Vector3d hand(-0.1, 0.0, 0.8);
    const Eigen::Vector3d cup(0.15, 0.05, 1.0);
    scene.balls = {ball("hand", hand), ball("cup", cup)};
    const auto seen = trackScene(scene, {spec("cup"), spec("hand")});  // the order of markers.json
    QVERIFY(seen[0].valid && seen[1].valid);
    QVERIFY((seen[0].position_k - cup).norm() < 0.012);
    QVERIFY((seen[1].position_k - hand).norm() < 0.012);
  }

  void aHiddenMarkerIsInvalidAndTheOthersAreNot() {
    Scene scene;
    const Ball hand = ball("hand", {0.0, 0.0, 0.9});
    scene.balls = {hand, ball("cup", {0.2, 0.1, 1.0})};
    scene.occluders.push_back({{-0.05, -0.05}, {0.05, 0.05}, 0.5});  // a grey box in front of the hand
    const auto seen = trackScene(scene, {spec("hand"), spec("cup")});
    QVERIFY(!seen[0].valid);
    QCOMPARE(seen[0].blob_px, 0);
    QVERIFY(seen[1].valid);
  }

  void aMostlyHiddenMarkerIsTooSmallToCount() {
    // Only a sliver of the ball shows past the occluder's edge: fewer pixels than min_blob_px.
    Scene scene;
    scene.balls = {ball("hand", {0.0, 0.0, 0.9})};
    const double edge_m = (0.025 - 0.0035) * 0.5 / 0.9;  // the box ends 3.5 mm short of the ball's rim
    scene.occluders.push_back({{-0.2, -0.2}, {edge_m, 0.2}, 0.5});
    const MarkerObservation seen = trackScene(scene, {spec("hand")}).front();
    QVERIFY2(seen.blob_px > 0 && seen.blob_px < TrackingParams{}.min_blob_px,
             qPrintable(QString("blob of %1 px").arg(seen.blob_px)));
    QVERIFY(!seen.valid);
  }

  void holesInTheDepthAreIgnored() {
    const Ball hand = ball("hand", {0.05, -0.02, 0.85});
    const cv::Rect image = imageOf(hand);
    Scene scene;
    scene.balls = {hand};
    // The left half of the ball has no depth: the median of the rest still gives the centre.
    scene.depth_holes = {cv::Rect(image.x, image.y, image.width / 2, image.height)};
    const MarkerObservation half = trackScene(scene, {spec("hand")}).front();
    QVERIFY(half.valid);
    QVERIFY(half.depth_px > 0 && half.depth_px < half.blob_px);
    QVERIFY2((half.position_k - hand.centre_k).norm() < 0.012,
             qPrintable(QString("error %1 m").arg((half.position_k - hand.centre_k).norm())));
    // Scattered holes (every third pixel) do not pull the depth towards 0.
    scene.depth_holes.clear();
    for (int v = image.y; v < image.y + image.height; ++v) {
      for (int u = image.x + v % 3; u < image.x + image.width; u += 3) {
        scene.depth_holes.emplace_back(u, v, 1, 1);
      }
    }
    const MarkerObservation sparse = trackScene(scene, {spec("hand")}).front();
    QVERIFY(sparse.valid);
    QVERIFY((sparse.position_k - hand.centre_k).norm() < 0.012);
    // No depth at all on the ball: seen in colour, but invalid, never a position at depth 0.
    scene.depth_holes = {image};
    const MarkerObservation none = trackScene(scene, {spec("hand")}).front();
    QVERIFY(none.blob_px > TrackingParams{}.min_blob_px);
    QCOMPARE(none.depth_px, 0);
    QVERIFY(!none.valid);
  }

  void theLargestBlobWins() {
    Scene scene;
    const Eigen::Vector3d big(-0.1, 0.0, 0.7);
    Ball small = ball("hand", {0.2, 0.1, 1.2});
    small.radius_m = 0.01;
    scene.balls = {small, ball("hand", big)};
    const MarkerObservation seen = trackScene(scene, {spec("hand")}).front();
    QVERIFY(seen.valid);
    QVERIFY((seen.position_k - big).norm() < 0.012);
  }

  void redsHueWrapsThroughZero() {
    // Two reds either side of hue 0 (about 175 and 5 in OpenCV's 0-179) are both the hand's colour.
    for (const std::array<std::uint8_t, 3> rgb :
         {std::array<std::uint8_t, 3>{210, 40, 80}, std::array<std::uint8_t, 3>{210, 70, 40}}) {
      Scene scene;
      Ball hand = ball("hand", {0, 0, 0.9});
      hand.rgb = rgb;
      scene.balls = {hand};
      QVERIFY(trackScene(scene, {spec("hand")}).front().valid);
    }
    // Green is not red.
    Scene scene;
    scene.balls = {ball("cup", {0, 0, 0.9})};
    QVERIFY(!trackScene(scene, {spec("hand")}).front().valid);
  }

  void aMarkerLostIsNotGuessedFromTheFrameBefore() {
    MarkerTracker tracker(kKinect, {spec("hand")});
    Scene seen;
    seen.balls = {ball("hand", {0, 0, 0.9})};
    const CameraFrame first = marker_scene::render(seen, kKinect);
    QVERIFY(tracker.track(first.rgb, first.depth).front().valid);
    const CameraFrame empty = marker_scene::render(Scene{}, kKinect);
    QVERIFY(!tracker.track(empty.rgb, empty.depth).front().valid);
  }

  void badMarkersAndIntrinsicsAreNamed() {
    MarkerSpec m = spec("hand");
    m.hsv_max = {200, 255, 255};
    QCOMPARE(validateMarker(m).size(), std::size_t{1});
    m = spec("hand");
    m.radius_m = -0.01;
    QCOMPARE(validateMarker(m).size(), std::size_t{1});
    QVERIFY(validateMarker(spec("cup")).empty());
    CameraIntrinsics c;
    c.fx = 0;
    c.depth_scale_m = -1;
    QCOMPARE(validateIntrinsics(c).size(), std::size_t{2});
    QVERIFY(validateIntrinsics(kKinect).empty());
  }
};

QTEST_GUILESS_MAIN(TstMarkerTracking)
#include "tst_marker_tracking.moc"
