// The camera tracker's thread: the newest hand sample reaches latest() (the tick's side) through the
// lock-free hand-over, the objects by name, the image for the gaze screen, a failing source ends in
// "no hand" rather than the last position; and the Kinect without a device answers with one line.
#include "devices/camera/camera_files.h"
#include "devices/camera/camera_tracker.h"
#include "devices/camera/kinect1_source.h"
#include "devices/camera/replay_source.h"
#include "tools/marker_scene/marker_scene.h"

#include <QFile>
#include <QtTest>

#include <deque>

using namespace reachstim;
using namespace reachstim::camera;

namespace {

const std::string kDemo = REACHSTIM_SOURCE_DIR "/resources/camera/demo_replay";

// Frames handed in by the test; an error once `fail` is set.
class ScriptedSource final : public FrameSource {
 public:
  std::mutex mutex;
  std::deque<CameraFrame> frames;
  bool fail = false;

  Result<bool> next(CameraFrame* frame, int timeout_ms) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 5)));
    std::lock_guard lock(mutex);
    if (fail) {
      return Error{"scripted: the camera is gone"};
    }
    if (frames.empty()) {
      return false;
    }
    *frame = frames.front();
    frames.pop_front();
    return true;
  }
  std::string description() const override { return "scripted"; }
};

CameraFrame frameWithHandAt(const Eigen::Vector3d& hand, double time_s, bool visible = true) {
  marker_scene::Scene scene;
  if (visible) {
    scene.balls.push_back({kHandMarker, hand, 0.025, marker_scene::markerColour(kHandMarker)});
  }
  scene.balls.push_back({"cup", {0.2, 0.1, 1.0}, 0.03, marker_scene::markerColour("cup")});
  CameraFrame frame = marker_scene::render(scene, CameraIntrinsics{});
  frame.time_s = time_s;
  return frame;
}

}  // namespace

class TstCameraTracker : public QObject {
  Q_OBJECT

 private slots:
  void theNewestSampleReachesTheTickAndALostHandIsNotKept() {
    auto owned = std::make_unique<ScriptedSource>();
    ScriptedSource* source = owned.get();
    CameraTracker tracker(std::move(owned), {CameraIntrinsics{}, defaultMarkers()});
    QVERIFY(!tracker.latest().valid);  // nothing seen yet
    const Eigen::Vector3d hand(-0.05, 0.02, 0.9);
    {
      std::lock_guard lock(source->mutex);
      source->frames.push_back(frameWithHandAt(hand, 1.0));
    }
    QTRY_VERIFY(tracker.latest().valid);
    const TrackerSample first = tracker.latest();
    QCOMPARE(first.time_s, 1.0);
    QVERIFY((first.hand_k - hand).norm() < 0.012);
    // The cup by name, the hand is no object, an unknown name is NaN.
    const auto objects = tracker.locateObjects({"cup", "hand", "vase"}, 7);
    QVERIFY((objects[0] - Eigen::Vector3d(0.2, 0.1, 1.0)).norm() < 0.015);
    QVERIFY(objects[1].hasNaN() && objects[2].hasNaN());
    // The image for the gaze screen, once per new frame.
    CameraImage image;
    QVERIFY(tracker.latestImage(&image));
    QCOMPARE(image.width, 640);
    QCOMPARE(image.rgb.size(), std::size_t{640 * 480 * 3});
    QVERIFY(!tracker.latestImage(&image));
    // The next frame does not see the hand: invalid at once, not the position before.
    {
      std::lock_guard lock(source->mutex);
      source->frames.push_back(frameWithHandAt(hand, 2.0, false));
    }
    QTRY_COMPARE(tracker.latest().time_s, 2.0);
    QVERIFY(!tracker.latest().valid);
    QCOMPARE(tracker.status().frames, std::int64_t{2});
    QVERIFY(tracker.status().running);
  }

  void aFailingSourceLeavesNoHand() {
    auto owned = std::make_unique<ScriptedSource>();
    ScriptedSource* source = owned.get();
    CameraTracker tracker(std::move(owned), {CameraIntrinsics{}, defaultMarkers()});
    {
      std::lock_guard lock(source->mutex);
      source->frames.push_back(frameWithHandAt({0, 0, 0.8}, 1.0));
    }
    QTRY_VERIFY(tracker.latest().valid);
    {
      std::lock_guard lock(source->mutex);
      source->fail = true;
    }
    QTRY_VERIFY(!tracker.status().running);
    QCOMPARE(tracker.status().failure, std::string("scripted: the camera is gone"));
    QVERIFY(!tracker.latest().valid);
  }

  void theDemoReplayDrivesTheTracker() {
    auto folder = ReplayFolder::open(kDemo);
    QVERIFY2(folder, folder.error().c_str());
    CameraSetup setup = folder->setup();
    CameraTracker tracker(std::make_unique<ReplaySource>(std::move(folder.value())), setup);
    QTRY_VERIFY(tracker.latest().valid);
    QVERIFY(std::abs(tracker.latest().hand_k.z() - 0.95) < 0.2);
    QTRY_VERIFY(tracker.status().frames >= 5);
    QCOMPARE(tracker.description(), "replay of " + kDemo);
  }

  void theKinectWithoutADeviceSaysSoInOneLine() {
    auto kinect = Kinect1Source::open();
    QVERIFY(!kinect);  // no Kinect on the machines that run the tests
    QVERIFY2(kinect.error().rfind("kinect1: ", 0) == 0, kinect.error().c_str());
    QVERIFY(kinect.error().find('\n') == std::string::npos);
    // What a failed open means, with the rule that grants access; the rule names the camera's USB id.
    const std::string opened = kinectOpenError(0, -3);
    QVERIFY(opened.find("permission") != std::string::npos);
    QVERIFY(opened.find(kKinectUdevRule) != std::string::npos);
    QFile rule(QString(REACHSTIM_SOURCE_DIR "/resources/udev/") + kKinectUdevRule);
    QVERIFY(rule.open(QIODevice::ReadOnly));
    const QByteArray text = rule.readAll();
    QVERIFY(text.contains("ATTRS{idVendor}==\"045e\", ATTRS{idProduct}==\"02ae\""));
  }
};

QTEST_GUILESS_MAIN(TstCameraTracker)
#include "tst_camera_tracker.moc"
