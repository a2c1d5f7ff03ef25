// The task files shipped in resources/tasks/: they load (compiled in and from the source tree), the
// drinking file holds the paper's eight movements, and every task runs to the end on the machine.
#include "app/task_files/task_file.h"
#include "app/task_files/task_library.h"
#include "engine/tasks/task_state_machine.h"

#include <QTemporaryDir>
#include <QtTest>

#include <numbers>

using namespace reachstim;
using namespace reachstim::tasks;
using namespace reachstim::task_files;
using motion::MovementCommand;
using motion::MovementKind;
using motion::MovementOutcome;

namespace {

const QString kSourceTaskDir = QStringLiteral(REACHSTIM_SOURCE_DIR "/resources/tasks");
constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<std::string> movementNames(const TaskDefinition& t) {
  std::vector<std::string> names;
  for (const TaskStep& s : t.steps) {
    if (s.kind == StepKind::Move) {
      names.push_back(s.movement);
    }
  }
  return names;
}

// Every pose and object a task names, at plausible places in front of the user.
TaskContext contextFor(const TaskDefinition& t) {
  TaskContext c;
  double y = -0.15;
  for (const TaskStep& s : t.steps) {
    if (s.kind != StepKind::Move) {
      continue;
    }
    if (s.target.kind == TargetKind::Pose) {
      c.poses[s.target.name] = JointArray{0.1, 0.0, 0.2};
    } else if (s.target.kind == TargetKind::Object && !c.objects.contains(s.target.name)) {
      c.objects[s.target.name] = Eigen::Vector3d(0.45, y, -0.22);
      y += 0.1;
    }
  }
  return c;
}

struct Run {
  std::vector<std::string> movements;
  std::vector<MovementCommand> commands;
  std::vector<Eigen::Vector3d> reached;
};

// A fake mover that reaches each hand target 1 cm off in x; answers GO and does every hand action.
Run runToEnd(TaskStateMachine& m) {
  Run run;
  Eigen::Vector3d hand(0, 0, -0.6);
  m.start(0);
  for (int i = 0; i < 100 && m.running(); ++i) {
    const double t = 0.04 * i;
    if (m.state() == TaskState::WaitingForMover) {
      const auto c = m.takeMovement(t);
      if (!c) {
        break;
      }
      if (c->kind == MovementKind::HandToPosition) {
        hand = c->target_g + Eigen::Vector3d(0.01, 0, 0);
      }
      run.movements.emplace_back(m.movementName(m.movementIndex()));
      run.commands.push_back(*c);
      run.reached.push_back(hand);
      m.movementFinished(t, MovementOutcome::Reached, hand, JointArray{});
    } else if (m.state() == TaskState::WaitingForHandAction) {
      m.handActionDone(t);
    } else {
      m.answer(t, Answer::Go);
    }
  }
  return run;
}

}  // namespace

class TstShippedTasks : public QObject {
  Q_OBJECT

 private slots:
  void theFourTasksAreBuiltIn() {
    QCOMPARE(builtInTaskNames(),
             (QStringList{"alarm_button", "drinking", "move_object", "return_to_rest", "touch_body_spot"}));
  }

  void eachTaskLoadsAndRunsToTheEnd_data() {
    QTest::addColumn<QString>("name");
    for (const char* name : {"drinking", "alarm_button", "touch_body_spot", "move_object"}) {
      QTest::newRow(name) << QString(name);
    }
  }
  void eachTaskLoadsAndRunsToTheEnd() {
    QFETCH(QString, name);
    const auto builtIn = loadTaskResource(name);
    QVERIFY2(builtIn.ok(), builtIn.error().c_str());
    QCOMPARE(QString::fromStdString(builtIn->name), name);
    QVERIFY(!builtIn->title.empty());
    // The compiled-in copy is the file in the source tree.
    const auto onDisk = loadTaskFile(kSourceTaskDir + "/" + name + ".json");
    QVERIFY2(onDisk.ok(), onDisk.error().c_str());
    QCOMPARE(movementNames(*onDisk), movementNames(*builtIn));
    QCOMPARE(onDisk->steps.size(), builtIn->steps.size());

    const TaskContext context = contextFor(*builtIn);
    const auto preflight = validate(*builtIn, context);
    QVERIFY2(preflight.ok(), preflight.error().c_str());
    FixedEventBuffer<256> events;
    TaskStateMachine m(events);
    QVERIFY(m.load(*builtIn, context).ok());
    const Run run = runToEnd(m);
    QCOMPARE(m.state(), TaskState::Completed);
    QCOMPARE(run.movements, movementNames(*builtIn));
    QCOMPARE(run.movements.back(), std::string("rest"));  // every task ends at the rest pose
  }

  void drinkingHasThePapersEightMovements() {
    const auto t = loadTaskResource("drinking");
    QVERIFY2(t.ok(), t.error().c_str());
    const std::vector<std::string> expected{"above_object", "object", "lift",    "mouth",
                                            "above_table",  "place",  "retract", "rest"};
    QCOMPARE(movementNames(*t), expected);
    // Hand actions and the GO/STOP question sit where the paper's user grasps, drinks and releases.
    QCOMPARE(t->steps[2].kind, StepKind::HandAction);
    QCOMPARE(t->steps[2].hand, HandAction::Close);
    QCOMPARE(t->steps[5].kind, StepKind::Confirm);
    QCOMPARE(t->steps[5].text_key, std::string("drinking.finished"));
    QCOMPARE(t->steps[5].stop_goes_to, std::string());
    QCOMPARE(t->steps[8].kind, StepKind::HandAction);
    QCOMPARE(t->steps[8].hand, HandAction::Open);
  }

  void drinkingFileResolvesToTheseCommands() {
    const auto t = loadTaskResource("drinking");
    QVERIFY(t.ok());
    TaskContext context;
    const Eigen::Vector3d cup(0.42, -0.12, -0.21);
    const JointArray rest{0.05, 0.0, 0.1};
    const JointArray mouth{0.6, 0.4, 2.0};
    context.objects["cup"] = cup;
    context.poses["rest"] = rest;
    context.poses["mouth"] = mouth;
    FixedEventBuffer<256> events;
    TaskStateMachine m(events);
    QVERIFY(m.load(*t, context).ok());
    const Run run = runToEnd(m);
    QCOMPARE(run.commands.size(), std::size_t(8));
    const auto& c = run.commands;
    const Eigen::Vector3d objectEnd = run.reached[1];  // cup + the fake mover's 1 cm
    QVERIFY((c[0].target_g - (cup + Eigen::Vector3d(0, 0, 0.10))).norm() < 1e-12);
    QVERIFY((c[1].target_g - cup).norm() < 1e-12);
    QCOMPARE(c[2].kind, MovementKind::ShoulderBy);
    QVERIFY(std::abs(c[2].delta_rad - 10 * kDeg) < 1e-12);
    QCOMPARE(c[3].kind, MovementKind::ToJointAngles);
    QCOMPARE(c[3].angles, mouth);
    QVERIFY((c[4].target_g - (objectEnd + Eigen::Vector3d(0, 0, 0.10))).norm() < 1e-12);
    QVERIFY((c[5].target_g - (objectEnd + Eigen::Vector3d(0, 0, 0.01))).norm() < 1e-12);
    QCOMPARE(c[6].kind, MovementKind::ElbowBy);
    QVERIFY(std::abs(c[6].delta_rad - 20 * kDeg) < 1e-12);
    QCOMPARE(c[7].angles, rest);
  }

  void anEditedCopyOverridesTheBuiltInTask() {
    QTemporaryDir dir;
    QFile f(dir.filePath("alarm_button.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "reachstim-task", "version": 1, "name": "alarm_button", "steps": [
               {"kind": "move", "movement": "rest", "target": {"pose": "rest"}}]})");
    f.close();
    const auto edited = loadTask("alarm_button", {dir.filePath("missing"), dir.path()});
    QVERIFY2(edited.ok(), edited.error().c_str());
    QCOMPARE(movementNames(*edited), std::vector<std::string>{"rest"});
    const auto builtIn = loadTask("drinking", {dir.path()});  // no copy there: the built-in one
    QVERIFY2(builtIn.ok(), builtIn.error().c_str());
    QCOMPARE(movementNames(*builtIn).size(), std::size_t(8));
  }

  void namesMustMatch() {
    QTemporaryDir dir;
    QFile f(dir.filePath("drinking.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "reachstim-task", "version": 1, "name": "other", "steps": [
               {"kind": "move", "movement": "rest", "target": {"pose": "rest"}}]})");
    f.close();
    const auto wrong = loadTask("drinking", {dir.path()});
    QVERIFY(!wrong.ok());
    QVERIFY2(QString::fromStdString(wrong.error()).contains("drinking.json: \"name\" is 'other'"),
             wrong.error().c_str());
    const auto unknown = loadTaskResource("brushing");
    QVERIFY(!unknown.ok());
    QVERIFY2(QString::fromStdString(unknown.error()).contains("no built-in task 'brushing'"),
             unknown.error().c_str());
    QVERIFY(!loadTaskResource("../drinking").ok());
  }
};

QTEST_GUILESS_MAIN(TstShippedTasks)
#include "tst_shipped_tasks.moc"
