// Replay folders: the shipped demo recording tracked against its truth.csv (and shown to be the
// generator's output), every kind of bad folder refused with one line naming the file, and the paced
// playback of ReplaySource.
#include "devices/camera/replay_source.h"
#include "devices/camera/replay_tracking.h"
#include "tools/marker_scene/marker_scene.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <map>
#include <sstream>

using namespace reachstim;
using namespace reachstim::camera;

namespace {

const std::string kDemo = REACHSTIM_SOURCE_DIR "/resources/camera/demo_replay";

struct Truth {
  bool visible = true;
  Eigen::Vector3d centre_k;
};

// truth.csv by (frame, marker).
std::map<std::pair<std::int64_t, std::string>, Truth> readTruth(const std::string& dir) {
  std::map<std::pair<std::int64_t, std::string>, Truth> truth;
  std::ifstream in(dir + "/truth.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string frame, time, name, visible, x, y, z;
    std::getline(s, frame, ',');
    std::getline(s, time, ',');
    std::getline(s, name, ',');
    std::getline(s, visible, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    std::getline(s, z, ',');
    truth[{std::stoll(frame), name}] = {visible == "1", {std::stod(x), std::stod(y), std::stod(z)}};
  }
  return truth;
}

// A copy of the demo folder in `dir` to break one file of: the text files copied, the images linked
// (overwrite() replaces a link, never the shipped image behind it).
std::string copyDemo(const QTemporaryDir& dir) {
  for (const QString& name : QDir(QString::fromStdString(kDemo)).entryList(QDir::Files)) {
    const QString from = QString::fromStdString(kDemo) + "/" + name;
    if (name.endsWith(".png")) {
      QFile::link(from, dir.filePath(name));
    } else {
      QFile::copy(from, dir.filePath(name));
    }
  }
  return dir.path().toStdString();
}

void overwrite(const std::string& path, const QByteArray& text) {
  QFile::remove(QString::fromStdString(path));
  QFile file(QString::fromStdString(path));
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(text);
}

}  // namespace

class TstReplayFolder : public QObject {
  Q_OBJECT

 private slots:
  void theDemoRecordingIsTrackedWithinMillimetres() {
    auto folder = ReplayFolder::open(kDemo);
    QVERIFY2(folder, folder.error().c_str());
    QCOMPARE(folder->entries().size(), std::size_t{20});
    const auto truth = readTruth(kDemo);
    QCOMPARE(truth.size(), std::size_t{60});
    double sum_m = 0.0;
    double worst_m = 0.0;
    int valid = 0;
    std::vector<std::int64_t> handLost;
    auto tracked = trackReplay(*folder, [&](const FrameObservations& seen) {
      for (std::size_t m = 0; m < seen.markers.size(); ++m) {
        const std::string& name = folder->setup().markers[m].name;
        const Truth& t = truth.at({seen.frame, name});
        const MarkerObservation& o = seen.markers[m];
        if (!o.valid) {
          handLost.push_back(name == "hand" ? seen.frame : -1);
          continue;
        }
        QVERIFY2(t.visible,
                 qPrintable(QString("frame %1: hidden %2 reported").arg(seen.frame).arg(name.c_str())));
        const double error = (o.position_k - t.centre_k).norm();
        sum_m += error;
        worst_m = std::max(worst_m, error);
        ++valid;
      }
    });
    QVERIFY2(tracked, tracked.error().c_str());
    // Hidden behind the box in frames 6 and 7, no depth at all in frame 14; half the depth missing in 10
    // and 11 is still enough. The cup and the item are seen in every frame.
    QCOMPARE(handLost, (std::vector<std::int64_t>{6, 7, 14}));
    QCOMPARE(valid, 57);
    qInfo("demo recording: %d valid markers, mean error %.1f mm, worst %.1f mm", valid, 1000 * sum_m / valid,
          1000 * worst_m);
    QVERIFY(worst_m < 0.012);
  }

  void theDemoRecordingIsTheGeneratorsOutput() {
    QTemporaryDir dir;
    QVERIFY(marker_scene::writeSequence(marker_scene::demoSequence(), dir.path().toStdString()));
    for (const char* name : {"frames.csv", "truth.csv", "markers.json", "intrinsics.json"}) {
      QFile made(dir.filePath(name));
      QFile shipped(QString::fromStdString(kDemo + "/" + name));
      QVERIFY(made.open(QIODevice::ReadOnly) && shipped.open(QIODevice::ReadOnly));
      QCOMPARE(made.readAll(), shipped.readAll());
    }
    for (const char* name : {"color_006.png", "depth_010.png"}) {
      const cv::Mat made = cv::imread(dir.filePath(name).toStdString(), cv::IMREAD_UNCHANGED);
      const cv::Mat shipped = cv::imread(kDemo + "/" + name, cv::IMREAD_UNCHANGED);
      QVERIFY(!made.empty() && made.size() == shipped.size() && made.type() == shipped.type());
      QCOMPARE(cv::norm(made, shipped, cv::NORM_INF), 0.0);
    }
  }

  void badFoldersAreRefusedWithOneLine_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("content");  // empty: the file is removed
    QTest::addColumn<QString>("expected");
    QTest::newRow("no intrinsics") << "intrinsics.json" << QByteArray() << "intrinsics.json: cannot be read";
    QTest::newRow("intrinsics not JSON")
        << "intrinsics.json" << QByteArray("{") << "intrinsics.json: not JSON";
    QTest::newRow("intrinsics field")
        << "intrinsics.json" << QByteArray(R"({"width": 640})") << "'height' is missing";
    QTest::newRow("zero focal length")
        << "intrinsics.json"
        << QByteArray(R"({"width":640,"height":480,"fx":0,"fy":525,"cx":1,"cy":1,"depth_scale_m":0.001})")
        << "fx and fy must be positive";
    QTest::newRow("markers not a list") << "markers.json" << QByteArray("{}") << "must be a non-empty list";
    QTest::newRow("hue out of range")
        << "markers.json"
        << QByteArray(R"([{"name":"hand","hsv_min":[0,0,0],"hsv_max":[200,255,255],"radius_m":0.02}])")
        << "H 0-179";
    QTest::newRow("hsv not three")
        << "markers.json"
        << QByteArray(R"([{"name":"hand","hsv_min":[0,0],"hsv_max":[9,255,255],"radius_m":0.02}])")
        << "'hsv_min' must be a list [h, s, v]";
    QTest::newRow("twice the same name")
        << "markers.json"
        << QByteArray(R"([{"name":"cup","hsv_min":[1,1,1],"hsv_max":[9,255,255],"radius_m":0.02},)"
                      R"({"name":"cup","hsv_min":[1,1,1],"hsv_max":[9,255,255],"radius_m":0.02}])")
        << "appears twice";
    QTest::newRow("no frames.csv") << "frames.csv" << QByteArray() << "frames.csv: cannot be read";
    QTest::newRow("bad header") << "frames.csv" << QByteArray("frame,time,color,depth\n")
                                << "the header must be";
    QTest::newRow("bad row") << "frames.csv" << QByteArray("frame,time_s,color,depth\n0,zero,a.png,b.png\n")
                             << "line 2: must be FRAME,TIME_S";
    QTest::newRow("missing image") << "frames.csv"
                                   << QByteArray("frame,time_s,color,depth\n0,0,gone.png,depth_000.png\n")
                                   << "gone.png does not exist";
    QTest::newRow("no frames") << "frames.csv" << QByteArray("frame,time_s,color,depth\n")
                               << "lists no frames";
  }
  void badFoldersAreRefusedWithOneLine() {
    QFETCH(QString, file);
    QFETCH(QByteArray, content);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const std::string root = copyDemo(dir);
    const std::string path = root + "/" + file.toStdString();
    if (content.isEmpty()) {
      QVERIFY(QFile::remove(QString::fromStdString(path)));
    } else {
      overwrite(path, content);
    }
    auto folder = ReplayFolder::open(root);
    QVERIFY(!folder);
    QVERIFY2(folder.error().find(expected.toStdString()) != std::string::npos, folder.error().c_str());
    QVERIFY(folder.error().find('\n') == std::string::npos);
    QVERIFY(!ReplayFolder::open(root + "/not-there"));
  }

  void unreadableImagesAreRefusedWhenRead() {
    QTemporaryDir dir;
    const std::string root = copyDemo(dir);
    overwrite(root + "/color_003.png", "not a PNG");
    const cv::Mat eightBit(480, 640, CV_8UC1, cv::Scalar(7));
    QFile::remove(QString::fromStdString(root + "/depth_005.png"));
    QVERIFY(cv::imwrite(root + "/depth_005.png", eightBit));
    auto folder = ReplayFolder::open(root);
    QVERIFY2(folder, folder.error().c_str());
    QVERIFY(folder->readFrame(2));
    auto broken = folder->readFrame(3);
    QVERIFY(!broken);
    QVERIFY2(broken.error().find("color_003.png: not a readable image") != std::string::npos,
             broken.error().c_str());
    auto shallow = folder->readFrame(5);
    QVERIFY(!shallow);
    QVERIFY2(shallow.error().find("not a 16-bit") != std::string::npos, shallow.error().c_str());
    int frames = 0;
    auto tracked = trackReplay(*folder, [&](const FrameObservations&) { ++frames; });
    QVERIFY(!tracked);
    QCOMPARE(frames, 3);  // stopped at the first bad frame
  }

  void replayPlaysAtTheRecordedPaceAndLoops() {
    auto folder = ReplayFolder::open(kDemo);
    QVERIFY(folder);
    ReplaySource source(std::move(folder.value()));
    QElapsedTimer clock;
    clock.start();
    CameraFrame frame;
    std::vector<double> times;
    while (times.size() < 22) {
      auto got = source.next(&frame, 100);
      QVERIFY2(got, got.error().c_str());
      if (*got) {
        times.push_back(frame.time_s);
        QCOMPARE(frame.rgb.type(), CV_8UC3);
        QCOMPARE(frame.depth.type(), CV_16UC1);
      }
    }
    // 22 frames at 30 Hz: the second round goes on where the first ended (frame 20 at 0.667 s).
    QVERIFY(std::abs(times[20] - 20.0 / 30.0) < 1e-3);
    QVERIFY(std::is_sorted(times.begin(), times.end()));
    QVERIFY2(clock.elapsed() >= 650, qPrintable(QString("%1 ms").arg(clock.elapsed())));
  }
};

QTEST_GUILESS_MAIN(TstReplayFolder)
#include "tst_replay_folder.moc"
