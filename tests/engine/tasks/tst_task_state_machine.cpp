// The Central Controller's state machine driven through whole tasks by a fake mover.
#include "engine/tasks/task_state_machine.h"
#include "tests/engine/tasks/drinking_fixture.h"

#include <QtTest>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace reachstim;
using namespace reachstim::tasks;
using namespace reachstim::tasks::testing;
using motion::MovementCommand;
using motion::MovementKind;
using motion::MovementOutcome;

namespace {

// Stands in for the sequential mover: reports where the hand "ended". HandTo targets end `error_g`
// away from the target, so a relative target that used the commanded instead of the reached position
// would be caught.
struct FakeMover {
  Eigen::Vector3d hand{0.0, -0.05, -0.60};
  Eigen::Vector3d error_g{0.02, -0.01, 0.005};

  Eigen::Vector3d execute(const MovementCommand& c) {
    switch (c.kind) {
      case MovementKind::HandToPosition:
        hand = c.target_g + error_g;
        break;
      case MovementKind::ToJointAngles:
        hand = Eigen::Vector3d(c.angles[0], c.angles[1], c.angles[2]);  // any distinct point will do
        break;
      case MovementKind::ShoulderBy:
      case MovementKind::ElbowBy:
        hand += Eigen::Vector3d(0, 0, c.delta_rad);
        break;
    }
    return hand;
  }
};

struct Run {
  std::vector<std::string> movements;
  std::vector<MovementCommand> commands;
  std::vector<Eigen::Vector3d> reached;
  std::vector<std::string> waits;  // "hand:close", "confirm:<key>" in the order they were asked
};

// Drives the machine until it leaves the running states, answering every question with `answer` and
// doing every hand action. Stops after `maxSteps` inputs so a broken machine cannot hang the test.
Run drive(TaskStateMachine& m, FakeMover& mover, Answer answer = Answer::Go, int maxSteps = 100) {
  Run run;
  double t = 1.0;
  for (int i = 0; i < maxSteps && m.running(); ++i, t += 0.04) {
    switch (m.state()) {
      case TaskState::ConfirmingStart:
        m.answer(t, Answer::Go);
        break;
      case TaskState::WaitingForMover: {
        const auto c = m.takeMovement(t);
        if (!c) {
          return run;
        }
        run.movements.emplace_back(m.movementName(m.movementIndex()));
        run.commands.push_back(*c);
        run.reached.push_back(mover.execute(*c));
        m.movementFinished(t, MovementOutcome::Reached, run.reached.back(), JointArray{});
        break;
      }
      case TaskState::WaitingForHandAction:
        run.waits.push_back(std::string("hand:") + name(m.currentStep()->hand));
        m.handActionDone(t);
        break;
      case TaskState::WaitingForConfirmation:
        run.waits.push_back("confirm:" + std::string(m.questionText()));
        m.answer(t, answer);
        break;
      default:
        break;
    }
  }
  return run;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() < 1e-12;
}

template <std::size_t N>
bool hasEvent(const FixedEventBuffer<N>& events, EventKind kind, const char* text) {
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].kind == kind && std::strstr(events[i].detail.data(), text) != nullptr) {
      return true;
    }
  }
  return false;
}

const Eigen::Vector3d kNaN3 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());

}  // namespace

class TstTaskStateMachine : public QObject {
  Q_OBJECT

  FixedEventBuffer<256> events_;

  // A machine with the drinking task loaded (Standby).
  void loadDrinking(TaskStateMachine& m, const TaskContext& context = drinkingContext()) {
    const auto loaded = m.load(drinkingTask(), context);
    QVERIFY2(loaded.ok(), loaded.error().c_str());
  }

 private slots:
  void init() { events_.clear(); }

  void drinkingRunsTheEightMovementsInOrder() {
    TaskStateMachine m(events_);
    QCOMPARE(m.state(), TaskState::Unloaded);
    QCOMPARE(m.question(), Question::None);
    loadDrinking(m);
    QCOMPARE(m.state(), TaskState::Standby);
    QCOMPARE(m.question(), Question::Start);
    QCOMPARE(m.movementCount(), 8);
    QVERIFY(m.start(0.5));
    QCOMPARE(m.question(), Question::ConfirmCancel);
    QCOMPARE(m.questionText(), std::string_view("Drink from a cup"));

    FakeMover mover;
    const Run run = drive(m, mover);
    QCOMPARE(m.state(), TaskState::Completed);
    QCOMPARE(m.question(), Question::Start);  // the standby screen again
    const std::vector<std::string> expected{"above_object", "object", "lift",    "mouth",
                                            "above_table",  "place",  "retract", "rest"};
    QCOMPARE(run.movements, expected);
    QCOMPARE(run.waits, (std::vector<std::string>{"hand:close", "confirm:drinking.finished", "hand:open"}));

    const auto& c = run.commands;
    QCOMPARE(c[0].kind, MovementKind::HandToPosition);
    QVERIFY(near(c[0].target_g, kCup + Eigen::Vector3d(0, 0, 0.10)));
    QCOMPARE(c[1].kind, MovementKind::HandToPosition);
    QVERIFY(near(c[1].target_g, kCup));
    QCOMPARE(c[2].kind, MovementKind::ShoulderBy);
    QCOMPARE(c[2].delta_rad, 10 * kDeg);
    QCOMPARE(c[3].kind, MovementKind::ToJointAngles);
    QCOMPARE(c[3].angles, kMouthPose);
    // Relative to where `object` really ended (the cup + the mover's error), not to the command.
    const Eigen::Vector3d objectEnd = run.reached[1];
    QVERIFY(!near(objectEnd, kCup));
    QCOMPARE(c[4].kind, MovementKind::HandToPosition);
    QVERIFY(near(c[4].target_g, objectEnd + Eigen::Vector3d(0, 0, 0.10)));
    QVERIFY(near(c[5].target_g, objectEnd + Eigen::Vector3d(0, 0, 0.01)));
    QCOMPARE(c[6].kind, MovementKind::ElbowBy);
    QCOMPARE(c[6].delta_rad, 20 * kDeg);
    QCOMPARE(c[7].kind, MovementKind::ToJointAngles);
    QCOMPARE(c[7].angles, kRestPose);

    QVERIFY(m.movementEnd(1).valid);
    QVERIFY(near(m.movementEnd(1).reached_g, objectEnd));
    QVERIFY(hasEvent(events_, EventKind::Confirmation, "confirmed task drinking"));
    QVERIFY(hasEvent(events_, EventKind::Confirmation, "GO: drinking.finished"));
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "movement mouth ended: reached"));
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "task drinking: completed"));
    QCOMPARE(events_.dropped(), std::size_t(0));
  }

  void namesAndIndicesFollowTheSteps() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    QCOMPARE(m.movementName(0), std::string_view("above_object"));
    QCOMPARE(m.movementName(7), std::string_view("rest"));
    QCOMPARE(m.movementName(8), std::string_view());
    QCOMPARE(m.movementName(-1), std::string_view());
    QVERIFY(!m.movementEnd(8).valid);
    QCOMPARE(m.stepIndex(), -1);
    QCOMPARE(m.currentStep(), nullptr);
    m.start(0);
    QCOMPARE(m.stepIndex(), -1);
    m.answer(0, Answer::Go);
    QCOMPARE(m.state(), TaskState::WaitingForMover);
    QCOMPARE(m.stepIndex(), 0);
    QCOMPARE(m.movementIndex(), 0);
    QCOMPARE(m.question(), Question::None);
    QCOMPARE(m.currentStep()->movement, std::string("above_object"));
  }

  void cancellingTheSelectionReturnsToStandby() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    QVERIFY(!m.answer(0, Answer::Go));  // no question open in Standby
    QVERIFY(m.start(0));
    QVERIFY(!m.start(0));
    QVERIFY(m.answer(0, Answer::Stop));
    QCOMPARE(m.state(), TaskState::Standby);
    QVERIFY(!m.takeMovement(0));
    QVERIFY(hasEvent(events_, EventKind::Confirmation, "cancelled task drinking"));
  }

  void objectPositionIsReadWhenTheMovementStarts() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    const Eigen::Vector3d moved(0.50, 0.05, -0.20);
    QVERIFY(m.setObjectPosition("cup", moved));  // the cup moved after the step began
    QVERIFY(!m.setObjectPosition("plate", moved));
    const auto c = m.takeMovement(1);
    QVERIFY(c.has_value());
    QVERIFY(near(c->target_g, moved + Eigen::Vector3d(0, 0, 0.10)));
    QVERIFY(!m.takeMovement(1));  // handed out once
  }

  void handActionGatesProgress() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    QVERIFY(!m.handActionDone(0));  // not asked yet
    for (int i = 0; i < 2; ++i) {
      QVERIFY(m.takeMovement(0));
      QVERIFY(m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{}));
    }
    QCOMPARE(m.state(), TaskState::WaitingForHandAction);
    QCOMPARE(m.question(), Question::HandAction);
    QCOMPARE(m.questionText(), std::string_view(kDefaultCloseHandText));
    QVERIFY(!m.takeMovement(0));
    QVERIFY(!m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{}));
    QVERIFY(!m.answer(0, Answer::Go));
    QCOMPARE(m.state(), TaskState::WaitingForHandAction);
    QVERIFY(m.handActionDone(0));
    QCOMPARE(m.state(), TaskState::WaitingForMover);
    QCOMPARE(m.movementName(m.movementIndex()), std::string_view("lift"));
  }

  void movementReportNeedsATakenCommand() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    QVERIFY(!m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{}));
    QCOMPARE(m.stepIndex(), 0);
  }

  void goStopGatesAndStopEndsTheTask() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    FakeMover mover;
    const Run run = drive(m, mover, Answer::Stop);
    QCOMPARE(m.state(), TaskState::Stopped);
    QCOMPARE(run.movements, (std::vector<std::string>{"above_object", "object", "lift", "mouth"}));
    QCOMPARE(run.waits.back(), std::string("confirm:drinking.finished"));
    QCOMPARE(m.currentStep(), nullptr);
    QCOMPARE(m.question(), Question::Start);
    QVERIFY(!m.takeMovement(0));
    QVERIFY(hasEvent(events_, EventKind::Confirmation, "STOP: drinking.finished"));
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "task drinking: stopped"));
  }

  void confirmationIgnoresOtherInputs() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    while (m.state() != TaskState::WaitingForConfirmation && m.running()) {
      if (m.state() == TaskState::WaitingForHandAction) {
        m.handActionDone(0);
      } else {
        QVERIFY(m.takeMovement(0));
        m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{});
      }
    }
    QCOMPARE(m.question(), Question::GoStop);
    QCOMPARE(m.questionText(), std::string_view("drinking.finished"));
    QVERIFY(!m.handActionDone(0));
    QVERIFY(!m.takeMovement(0));
    QCOMPARE(m.state(), TaskState::WaitingForConfirmation);
  }

  void stopCanJumpToANamedMovement() {
    TaskDefinition t;
    t.name = "jump";
    t.steps = {TaskStep::move("approach", MoveTarget::object("cup", Eigen::Vector3d(0, 0, 0.1))),
               TaskStep::confirm("touch.now", "rest"), TaskStep::move("touch", MoveTarget::object("cup")),
               TaskStep::move("rest", MoveTarget::pose("rest"))};
    TaskStateMachine m(events_);
    QVERIFY(m.load(t, drinkingContext()).ok());
    m.start(0);
    FakeMover mover;
    const Run stopped = drive(m, mover, Answer::Stop);
    QCOMPARE(stopped.movements, (std::vector<std::string>{"approach", "rest"}));
    QCOMPARE(m.state(), TaskState::Completed);
    QVERIFY(m.start(5));  // a second run of the same task, this time GO
    const Run went = drive(m, mover, Answer::Go);
    QCOMPARE(went.movements, (std::vector<std::string>{"approach", "touch", "rest"}));
  }

  void unreachableOrAbortedMovementAbortsTheTask_data() {
    QTest::addColumn<int>("outcome");
    QTest::newRow("unreachable") << int(MovementOutcome::Unreachable);
    QTest::newRow("aborted") << int(MovementOutcome::Aborted);
  }
  void unreachableOrAbortedMovementAbortsTheTask() {
    QFETCH(int, outcome);
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    QVERIFY(m.takeMovement(0));
    m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{});
    QVERIFY(m.takeMovement(0));  // `object`
    QVERIFY(m.movementFinished(0, MovementOutcome(outcome), kCup, JointArray{}));
    QCOMPARE(m.state(), TaskState::Aborted);
    QCOMPARE(m.abortReason(), AbortReason::MovementFailed);
    QVERIFY(std::strstr(m.errorText(), "'object'") != nullptr);
    QVERIFY(!m.takeMovement(0));
    QVERIFY(!m.handActionDone(0));
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "task drinking: aborted"));
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "movement 'object'"));
  }

  void saturatedAndTimedOutMovementsContinue() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    m.answer(0, Answer::Go);
    QVERIFY(m.takeMovement(0));
    m.movementFinished(0, MovementOutcome::Saturated, kCup, JointArray{});
    QVERIFY(m.takeMovement(0));
    m.movementFinished(0, MovementOutcome::TimedOut, kCup, JointArray{});
    QCOMPARE(m.state(), TaskState::WaitingForHandAction);
    QCOMPARE(m.movementEnd(1).outcome, MovementOutcome::TimedOut);
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, "movement above_object ended: saturated"));
  }

  void impossibleTargetsAbortWithAClearError_data() {
    QTest::addColumn<QString>("which");
    QTest::addColumn<QString>("message");
    QTest::newRow("object never tracked") << "no_cup"
                                          << "object 'cup' has no valid position";
    QTest::newRow("object position NaN") << "nan_cup"
                                         << "object 'cup' has no valid position";
    QTest::newRow("pose not taught") << "no_mouth"
                                     << "pose 'mouth' has not been taught";
    QTest::newRow("relative to a NaN end") << "nan_end"
                                           << "movement 'object' has no reached position";
  }
  void impossibleTargetsAbortWithAClearError() {
    QFETCH(QString, which);
    QFETCH(QString, message);
    TaskContext context = drinkingContext();
    if (which == "no_cup") {
      context.objects.clear();
    } else if (which == "no_mouth") {
      context.poses.erase("mouth");
    }
    TaskStateMachine m(events_);
    loadDrinking(m, context);
    if (which == "nan_cup") {
      QVERIFY(m.setObjectPosition("cup", kNaN3));
    }
    m.start(0);
    m.answer(0, Answer::Go);
    for (int guard = 0; guard < 20 && m.running(); ++guard) {
      if (m.state() == TaskState::WaitingForHandAction) {
        m.handActionDone(0);
      } else if (m.state() == TaskState::WaitingForConfirmation) {
        m.answer(0, Answer::Go);
      } else if (const auto c = m.takeMovement(0)) {
        const bool objectStep = m.movementName(m.movementIndex()) == "object";
        m.movementFinished(0, MovementOutcome::Reached, which == "nan_end" && objectStep ? kNaN3 : kCup,
                           JointArray{});
      }
    }
    QCOMPARE(m.state(), TaskState::Aborted);
    QCOMPARE(m.abortReason(), AbortReason::TargetUnresolvable);
    QCOMPARE(QString(m.errorText()), message);
    QVERIFY(hasEvent(events_, EventKind::PhaseChange, message.toUtf8().constData()));
  }

  void abortStopsARunningTaskAndIgnoresLateReports() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    QVERIFY(!m.abort(0));  // nothing running
    m.start(0);
    m.answer(0, Answer::Go);
    QVERIFY(m.takeMovement(0));
    QVERIFY(m.abort(1));
    QCOMPARE(m.state(), TaskState::Aborted);
    QCOMPARE(m.abortReason(), AbortReason::Requested);
    QVERIFY(!m.movementFinished(2, MovementOutcome::Reached, kCup, JointArray{}));
    QVERIFY(m.start(3));  // a new run after an abort
    QCOMPARE(m.abortReason(), AbortReason::None);
    QCOMPARE(QString(m.errorText()), QString());
  }

  void aNewRunForgetsThePreviousEnds() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    FakeMover mover;
    drive(m, mover);
    QVERIFY(m.movementEnd(1).valid);
    m.start(10);
    QVERIFY(!m.movementEnd(1).valid);
  }

  void loadIsRefusedWhileRunningAndForInvalidTasks() {
    TaskStateMachine m(events_);
    TaskDefinition empty;
    empty.name = "empty";
    const auto bad = m.load(empty, {});
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().find("no steps") != std::string::npos);
    QCOMPARE(m.state(), TaskState::Unloaded);
    loadDrinking(m);
    m.start(0);
    QVERIFY(!m.load(drinkingTask(), drinkingContext()).ok());
    QCOMPARE(m.state(), TaskState::ConfirmingStart);
  }

  void emergencyStopWorksInEveryState_data() {
    QTest::addColumn<int>("where");
    const char* names[] = {"unloaded",     "standby",     "confirming_start", "mover_pending",
                           "mover_moving", "hand_action", "go_stop",          "completed",
                           "stopped",      "aborted",     "emergency_stopped"};
    for (int i = 0; i < int(std::size(names)); ++i) {
      QTest::newRow(names[i]) << i;
    }
  }
  void emergencyStopWorksInEveryState() {
    QFETCH(int, where);
    TaskStateMachine m(events_);
    FakeMover mover;
    if (where >= 1) {
      loadDrinking(m);
    }
    if (where >= 2 && where <= 6) {
      m.start(0);
    }
    if (where >= 3 && where <= 6) {
      m.answer(0, Answer::Go);
    }
    if (where >= 4 && where <= 6) {
      QVERIFY(m.takeMovement(0));  // mover_moving: a command is out
    }
    if (where >= 5 && where <= 6) {
      m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{});
      QVERIFY(m.takeMovement(0));
      m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{});
      QCOMPARE(m.state(), TaskState::WaitingForHandAction);
    }
    if (where == 6) {
      m.handActionDone(0);
      for (int i = 0; i < 2; ++i) {
        QVERIFY(m.takeMovement(0));
        m.movementFinished(0, MovementOutcome::Reached, kCup, JointArray{});
      }
      QCOMPARE(m.state(), TaskState::WaitingForConfirmation);
    }
    if (where >= 7 && where <= 9) {
      m.start(0);
      drive(m, mover, where == 8 ? Answer::Stop : Answer::Go);
      if (where == 9) {
        m.start(0);
        m.answer(0, Answer::Go);
        m.abort(0);
      }
    }
    if (where == 10) {
      m.emergencyStop(0);
    }
    const TaskState before = m.state();

    events_.clear();
    m.emergencyStop(7.0);
    QCOMPARE(m.state(), TaskState::EmergencyStopped);
    QCOMPARE(m.question(), Question::None);
    QCOMPARE(m.movementIndex(), -1);
    QCOMPARE(hasEvent(events_, EventKind::EmergencyStop, "emergency stop in"),
             before != TaskState::EmergencyStopped);
    // Terminal until reset: nothing moves it on.
    QVERIFY(!m.start(8));
    QVERIFY(!m.answer(8, Answer::Go));
    QVERIFY(!m.takeMovement(8));
    QVERIFY(!m.movementFinished(8, MovementOutcome::Reached, kCup, JointArray{}));
    QVERIFY(!m.handActionDone(8));
    QVERIFY(!m.abort(8));
    QVERIFY(!m.load(drinkingTask(), drinkingContext()).ok());
    QCOMPARE(m.state(), TaskState::EmergencyStopped);
    QVERIFY(m.reset(9));
    QCOMPARE(m.state(), where == 0 ? TaskState::Unloaded : TaskState::Standby);
  }

  void resetIsRefusedWhileRunning() {
    TaskStateMachine m(events_);
    loadDrinking(m);
    m.start(0);
    QVERIFY(!m.reset(0));
    QCOMPARE(m.state(), TaskState::ConfirmingStart);
  }

  void eventsBeyondTheSinkCapacityAreCountedNotStored() {
    FixedEventBuffer<3> small;
    TaskStateMachine m(small);
    QVERIFY(m.load(drinkingTask(), drinkingContext()).ok());
    m.start(0);
    FakeMover mover;
    drive(m, mover);
    QCOMPARE(m.state(), TaskState::Completed);
    QCOMPARE(small.size(), std::size_t(3));
    QVERIFY(small.dropped() > 20);
    QVERIFY(std::strstr(small[0].detail.data(), "standby") != nullptr);
  }
};

QTEST_GUILESS_MAIN(TstTaskStateMachine)
#include "tst_task_state_machine.moc"
