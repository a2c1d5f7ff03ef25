// Task file parsing: good files become TaskDefinitions, bad ones give errors naming file and step.
#include "app/task_files/task_file.h"

#include <QTemporaryDir>
#include <QtTest>

#include <numbers>

using namespace reachstim::tasks;
using namespace reachstim::task_files;

namespace {

// A valid file with `steps` as its steps array.
QByteArray fileWithSteps(const QByteArray& steps) {
  return R"({"format": "reachstim-task", "version": 1, "name": "t", "title": "T", "steps": [)" + steps + "]}";
}

const QByteArray kRestStep = R"({"kind": "move", "movement": "rest", "target": {"pose": "rest"}})";

}  // namespace

class TstTaskFile : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString write(const char* name, const QByteArray& text) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
  }

 private slots:
  void parsesEveryStepAndTargetKind() {
    const auto t = parseTaskJson(fileWithSteps(R"(
      {"kind": "move", "movement": "a", "target": {"object": "cup", "offset_m": [0.1, -0.2, 0.3]}, "comment": "x"},
      {"kind": "move", "movement": "b", "target": {"relative_to": "a", "offset_m": [0, 0, 0.05]}},
      {"kind": "move", "movement": "c", "target": {"shoulder_by_deg": 10}},
      {"kind": "move", "movement": "d", "target": {"elbow_by_deg": -45}},
      {"kind": "hand", "action": "close"},
      {"kind": "hand", "action": "open", "text": "custom.open"},
      {"kind": "confirm", "text": "q", "stop_goes_to": "a"},
      {"kind": "confirm", "text": "q2"},
      {"kind": "move", "movement": "e", "target": {"pose": "rest"}})"),
                                 "t.json");
    QVERIFY2(t.ok(), t.error().c_str());
    QCOMPARE(t->name, std::string("t"));
    QCOMPARE(t->title, std::string("T"));
    QCOMPARE(t->steps.size(), std::size_t(9));
    const auto& s = t->steps;
    QCOMPARE(s[0].target.kind, TargetKind::Object);
    QCOMPARE(s[0].target.name, std::string("cup"));
    QCOMPARE(s[0].target.offset_g, Eigen::Vector3d(0.1, -0.2, 0.3));
    QCOMPARE(s[1].target.kind, TargetKind::RelativeTo);
    QCOMPARE(s[1].target.name, std::string("a"));
    QCOMPARE(s[1].target.offset_g, Eigen::Vector3d(0, 0, 0.05));
    QCOMPARE(s[2].target.kind, TargetKind::ShoulderBy);
    QCOMPARE(s[2].target.delta_rad, 10 * std::numbers::pi / 180);
    QCOMPARE(s[3].target.kind, TargetKind::ElbowBy);
    QCOMPARE(s[3].target.delta_rad, -45 * std::numbers::pi / 180);
    QCOMPARE(s[4].kind, StepKind::HandAction);
    QCOMPARE(s[4].hand, HandAction::Close);
    QCOMPARE(s[4].text_key, std::string(kDefaultCloseHandText));
    QCOMPARE(s[5].hand, HandAction::Open);
    QCOMPARE(s[5].text_key, std::string("custom.open"));
    QCOMPARE(s[6].kind, StepKind::Confirm);
    QCOMPARE(s[6].stop_goes_to, std::string("a"));
    QCOMPARE(s[7].stop_goes_to, std::string());
    QCOMPARE(s[8].target.kind, TargetKind::Pose);
    QCOMPARE(s[8].target.offset_g, Eigen::Vector3d::Zero().eval());
  }

  void loadsFromDisk() {
    const auto t = loadTaskFile(write("ok.json", fileWithSteps(kRestStep)));
    QVERIFY2(t.ok(), t.error().c_str());
    QCOMPARE(t->steps.front().movement, std::string("rest"));
  }

  void badFilesGiveErrorsNamingFileAndStep_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("malformed JSON") << QByteArray("{\n  \"name\": \"t\",\n  \"steps\": [,]\n}")
                                    << "bad.json: line 3, column";
    QTest::newRow("not an object") << QByteArray("[1, 2]") << "bad.json: the top level must be a JSON object";
    QTest::newRow("missing format") << QByteArray(R"({"version": 1, "name": "t", "steps": []})")
                                    << "bad.json: missing \"format\"";
    QTest::newRow("wrong format") << QByteArray(R"({"format": "x", "version": 1, "name": "t", "steps": []})")
                                  << "bad.json: \"format\" must be \"reachstim-task\"";
    QTest::newRow("wrong version")
        << QByteArray(R"({"format": "reachstim-task", "version": 2, "name": "t", "steps": []})")
        << "bad.json: \"version\" must be 1";
    QTest::newRow("missing name") << QByteArray(R"({"format": "reachstim-task", "version": 1, "steps": []})")
                                  << "bad.json: missing \"name\"";
    QTest::newRow("missing steps") << QByteArray(R"({"format": "reachstim-task", "version": 1, "name": "t"})")
                                   << "bad.json: missing \"steps\"";
    QTest::newRow("unknown top-level key")
        << QByteArray(R"({"format": "reachstim-task", "version": 1, "name": "t", "stpes": [], "steps": []})")
        << "bad.json: unknown key 'stpes'";
    QTest::newRow("empty task") << fileWithSteps("") << "bad.json: task 't' has no steps";
    QTest::newRow("step not an object")
        << fileWithSteps(kRestStep + ", 42") << "bad.json: steps[1]: a step must be an object";
    QTest::newRow("unknown step kind") << fileWithSteps(kRestStep + R"(, {"kind": "jump"})")
                                       << "bad.json: steps[1]: unknown step kind 'jump'";
    QTest::newRow("missing kind") << fileWithSteps(R"({"movement": "a"})")
                                  << "bad.json: steps[0]: missing \"kind\"";
    QTest::newRow("missing movement") << fileWithSteps(R"({"kind": "move", "target": {"pose": "rest"}})")
                                      << "bad.json: steps[0]: missing \"movement\"";
    QTest::newRow("movement not a string")
        << fileWithSteps(R"({"kind": "move", "movement": 3, "target": {"pose": "rest"}})")
        << "bad.json: steps[0]: \"movement\" must be a string";
    QTest::newRow("missing target") << fileWithSteps(R"({"kind": "move", "movement": "a"})")
                                    << "bad.json: steps[0]: missing \"target\"";
    QTest::newRow("no target kind") << fileWithSteps(R"({"kind": "move", "movement": "a", "target": {}})")
                                    << "bad.json: steps[0]: \"target\" needs exactly one of";
    QTest::newRow("two target kinds")
        << fileWithSteps(R"({"kind": "move", "movement": "a", "target": {"pose": "rest", "object": "cup"}})")
        << "(has object, pose)";
    QTest::newRow("typo in offset")
        << fileWithSteps(
               R"({"kind": "move", "movement": "a", "target": {"object": "cup", "ofset_m": [0, 0, 1]}})")
        << "bad.json: steps[0]: target: unknown key 'ofset_m'";
    QTest::newRow("offset on a pose")
        << fileWithSteps(
               R"({"kind": "move", "movement": "a", "target": {"pose": "rest", "offset_m": [0, 0, 1]}})")
        << "steps[0]: target: unknown key 'offset_m'";
    QTest::newRow("short offset")
        << fileWithSteps(
               R"({"kind": "move", "movement": "a", "target": {"object": "cup", "offset_m": [0, 1]}})")
        << "steps[0]: target: \"offset_m\" must be [x, y, z] in metres";
    QTest::newRow("angle not a number")
        << fileWithSteps(R"({"kind": "move", "movement": "a", "target": {"elbow_by_deg": "20"}})")
        << "steps[0]: target: \"elbow_by_deg\" must be a number";
    QTest::newRow("unknown hand action")
        << fileWithSteps(kRestStep + R"(, {"kind": "hand", "action": "wave"})")
        << "bad.json: steps[1]: unknown hand action 'wave'";
    QTest::newRow("confirm without text")
        << fileWithSteps(kRestStep + R"(, {"kind": "confirm"})") << "bad.json: steps[1]: missing \"text\"";
    QTest::newRow("key of another kind")
        << fileWithSteps(kRestStep + R"(, {"kind": "hand", "action": "open", "target": {}})")
        << "bad.json: steps[1]: unknown key 'target'";
    QTest::newRow("relative to a later movement (validation)")
        << fileWithSteps(R"({"kind": "move", "movement": "a", "target": {"relative_to": "rest"}}, )" +
                         kRestStep)
        << "bad.json: steps[0] (move 'a'): relative_to 'rest' must name an earlier movement";
    QTest::newRow("duplicate movement (validation)")
        << fileWithSteps(kRestStep + ", " + kRestStep)
        << "bad.json: steps[1] (move 'rest'): duplicate movement name";
  }
  void badFilesGiveErrorsNamingFileAndStep() {
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const auto t = parseTaskJson(text, "bad.json");
    QVERIFY(!t.ok());
    QVERIFY2(QString::fromStdString(t.error()).contains(expected), t.error().c_str());
    // The same through a real file: the error names the path.
    const QString path = write("bad.json", text);
    const auto fromDisk = loadTaskFile(path);
    QVERIFY(!fromDisk.ok());
    QVERIFY2(QString::fromStdString(fromDisk.error()).startsWith(path + ": "), fromDisk.error().c_str());
  }

  void missingFileNamesThePath() {
    const QString path = dir_.filePath("none.json");
    const auto t = loadTaskFile(path);
    QVERIFY(!t.ok());
    QVERIFY2(QString::fromStdString(t.error()).startsWith(path + ": cannot open"), t.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TstTaskFile)
#include "tst_task_file.moc"
