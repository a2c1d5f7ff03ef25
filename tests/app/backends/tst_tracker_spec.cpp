// BackendOptions::tracker: `replay:DIR` and `kinect1[:DIR]` make the colour-marker camera the bundle's
// tracker, object locator and camera view on either backend; bad specs and folders, and a Kinect that is
// not there, are one line each.
#include "app/backends/backend_factory.h"
#include "app/backends/tracker_spec.h"

#include <QtTest>

using namespace reachstim;

namespace {
const std::string kDemo = REACHSTIM_SOURCE_DIR "/resources/camera/demo_replay";
}

class TstTrackerSpec : public QObject {
  Q_OBJECT

 private slots:
  void specsAreParsed() {
    QCOMPARE(backends::parseTrackerSpec("kinect1")->kind, std::string("kinect1"));
    QCOMPARE(backends::parseTrackerSpec("kinect1:/etc/cam")->dir, std::string("/etc/cam"));
    QCOMPARE(backends::parseTrackerSpec("replay:/data/s1")->dir, std::string("/data/s1"));
    for (const char* bad : {"replay:", "kinect2", "", "camera"}) {
      auto parsed = backends::parseTrackerSpec(bad);
      QVERIFY2(!parsed, bad);
      QVERIFY(parsed.error().find('\n') == std::string::npos);
    }
    QVERIFY(backends::parseTrackerSpec("kinect9").error().find("kinect1[:DIR], replay:DIR") !=
            std::string::npos);
  }

  void aReplayBecomesTheVirtualPatientsCamera() {
    backends::BackendOptions options;
    options.tracker = "replay:" + kDemo;
    auto made = backends::makeBackends(options);
    QVERIFY2(made, made.error().c_str());
    QVERIFY(made->complete());
    QVERIFY(made->camera != nullptr);
    QVERIFY(made->clock != nullptr);  // still the virtual patient's arm
    QVERIFY(made->description.find("tracker: replay of " + kDemo) != std::string::npos);
    // The objects come from the recording's first frame: the cup at (0.14, 0.27, 1.05) m.
    const auto cup = made->objects->locateObjects({"cup"}, 1).front();
    QVERIFY2((cup - Eigen::Vector3d(0.14, 0.27, 1.05)).norm() < 0.012, "cup");
    QTRY_VERIFY(made->tracker->latest().valid);
    const auto report = made->reporters[static_cast<std::size_t>(bedside::DeviceRole::Tracker)]();
    QCOMPARE(report.name, std::string("camera"));
    QVERIFY(report.connected);
  }

  void badFoldersAndAMissingKinectAreOneLine() {
    backends::BackendOptions options;
    for (const std::string& spec :
         {"replay:/no/such/folder", "kinect1", "kinect1:/no/such/folder", "webcam"}) {
      options.tracker = spec;
      auto made = backends::makeBackends(options);
      QVERIFY2(!made, spec.c_str());
      QVERIFY2(made.error().find('\n') == std::string::npos, made.error().c_str());
    }
    options.tracker = "kinect1";
    QVERIFY(backends::makeBackends(options).error().rfind("kinect1: ", 0) == 0);
  }

  void noSpecKeepsTheBackendsTracker() {
    auto made = backends::makeBackends({});
    QVERIFY(made);
    QVERIFY(made->camera == nullptr);
  }
};

QTEST_GUILESS_MAIN(TstTrackerSpec)
#include "tst_tracker_spec.moc"
