// The camera's image on the gaze screen: the newest image replaces the placeholder, each object's target
// moves over its marker, and nothing changes while no new image comes.
#include "app/gui/camera_feed.h"
#include "engine/gaze/gaze_layout.h"

#include <QtTest>

using namespace reachstim;

namespace {

class FakeCamera final : public CameraView {
 public:
  CameraImage image;
  int copies = 0;
  bool latestImage(CameraImage* out) const override {
    if (image.frame < 0 || image.frame == out->frame) {
      return false;
    }
    *out = image;
    ++const_cast<FakeCamera*>(this)->copies;
    return true;
  }
};

QPointF centreOf(const QList<GazeScreen::Item>& items, const QString& id) {
  for (const auto& item : items) {
    if (item.id == id) {
      return item.rect.center();
    }
  }
  return {-1, -1};
}

}  // namespace

class TstCameraFeed : public QObject {
  Q_OBJECT

 private slots:
  void targetsMoveOverTheirMarkers() {
    const auto placed =
        gui::placeOnCameraImage(GazeScreen::placeholderWorkspace(), {{"cup", 320, 240}}, 640, 480);
    const gaze::Rect& a = gaze::kWorkspaceArea;
    QCOMPARE(centreOf(placed, "cup"), QPointF(a.x + a.w / 2, a.y + a.h / 2));
    // A target without a marker keeps its place.
    QCOMPARE(centreOf(placed, "item"), centreOf(GazeScreen::placeholderWorkspace(), "item"));
  }

  void theScreenShowsTheNewestImage() {
    GazeScreen screen;
    screen.resize(1000, 600);
    FakeCamera camera;
    gui::CameraFeed feed(camera, screen);
    const QRect before = screen.targetRect("cup");
    feed.poll();
    QCOMPARE(camera.copies, 0);  // no image yet: the placeholder stays
    camera.image = {640, 480, std::vector<std::uint8_t>(640 * 480 * 3, 90), 0, {{"cup", 600, 60}}};
    feed.poll();
    QCOMPARE(camera.copies, 1);
    const QRect after = screen.targetRect("cup");
    QVERIFY(after != before);
    const gaze::Rect& a = gaze::kWorkspaceArea;
    const QPointF expected(1000 * (a.x + a.w * 600 / 640), 600 * (a.y + a.h * 60 / 480));
    QVERIFY2(QLineF(after.center(), expected).length() < 3, "the cup's target sits on its marker");
    feed.poll();
    QCOMPARE(camera.copies, 1);  // the same frame is not copied twice
  }
};

QTEST_MAIN(TstCameraFeed)
#include "tst_camera_feed.moc"
