// validate() / preflightProblems(): each structural and context problem is caught and named.
#include "engine/tasks/task_validation.h"
#include "tests/engine/tasks/drinking_fixture.h"

#include <QtTest>

#include <limits>

using namespace reachstim;
using namespace reachstim::tasks;
using namespace reachstim::tasks::testing;

namespace {

TaskDefinition withSteps(std::vector<TaskStep> steps) {
  TaskDefinition t;
  t.name = "t";
  t.steps = std::move(steps);
  return t;
}

const TaskStep kRest = TaskStep::move("rest", MoveTarget::pose("rest"));

}  // namespace

class TstTaskValidation : public QObject {
  Q_OBJECT

 private slots:
  void drinkingIsValid() {
    const auto r = validate(drinkingTask());
    QVERIFY2(r.ok(), r.error().c_str());
    const auto p = validate(drinkingTask(), drinkingContext());
    QVERIFY2(p.ok(), p.error().c_str());
  }

  void catchesEachStructuralProblem_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("expected");
    const Eigen::Vector3d up(0, 0, 0.1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    cases_ = {
        {"empty task", withSteps({}), "task 't' has no steps"},
        {"no movements", withSteps({TaskStep::confirm("q")}), "task 't' has no movements"},
        {"bad task name", [] {
           auto t = withSteps({kRest});
           t.name = "my task";
           return t;
         }(),
         "task name 'my task'"},
        {"duplicate movement", withSteps({kRest, TaskStep::move("rest", MoveTarget::pose("mouth"))}),
         "steps[1] (move 'rest'): duplicate movement name (also steps[0])"},
        {"empty movement name", withSteps({TaskStep::move("", MoveTarget::pose("rest"))}),
         "steps[0] (move ''): movement name"},
        {"movement name with a comma", withSteps({TaskStep::move("a,b", MoveTarget::pose("rest"))}),
         "steps[0] (move 'a,b'): movement name"},
        {"empty object name", withSteps({TaskStep::move("a", MoveTarget::object(""))}),
         "steps[0] (move 'a'): object name '' is empty or invalid"},
        {"empty pose name", withSteps({TaskStep::move("a", MoveTarget::pose(""))}),
         "steps[0] (move 'a'): pose name"},
        {"relative to a missing movement", withSteps({kRest, TaskStep::move("b", MoveTarget::relativeTo("x", up))}),
         "steps[1] (move 'b'): relative_to 'x' names no movement of this task"},
        {"relative to a later movement",
         withSteps({TaskStep::move("a", MoveTarget::relativeTo("rest", up)), kRest}),
         "steps[0] (move 'a'): relative_to 'rest' must name an earlier movement (it is steps[1])"},
        {"relative to itself", withSteps({TaskStep::move("a", MoveTarget::relativeTo("a", up))}),
         "relative_to 'a' must name an earlier movement (it is steps[0])"},
        {"NaN offset", withSteps({TaskStep::move("a", MoveTarget::object("cup", Eigen::Vector3d(0, nan, 0)))}),
         "steps[0] (move 'a'): offset must be finite"},
        {"offset of 2 m", withSteps({TaskStep::move("a", MoveTarget::object("cup", Eigen::Vector3d(0, 0, 2)))}),
         "at most 1 m"},
        {"NaN angle", withSteps({TaskStep::move("a", MoveTarget::shoulderBy(nan))}),
         "steps[0] (move 'a'): angle change must be finite"},
        {"elbow by 200 deg", withSteps({TaskStep::move("a", MoveTarget::elbowBy(200 * kDeg))}),
         "within +-180 deg"},
        {"question without text", withSteps({kRest, TaskStep::confirm("")}),
         "steps[1] (confirm): a GO/STOP question needs a text key"},
        {"hand action without text", [] {
           auto t = withSteps({kRest, TaskStep::handAction(HandAction::Open)});
           t.steps[1].text_key.clear();
           return t;
         }(),
         "steps[1] (hand): a hand action needs a text key"},
        {"STOP jump to a missing movement", withSteps({kRest, TaskStep::confirm("q", "home")}),
         "steps[1] (confirm): stop_goes_to 'home' names no movement of this task"},
        {"STOP jump past a needed movement",
         withSteps({TaskStep::confirm("q", "up"), TaskStep::move("down", MoveTarget::object("cup")),
                    TaskStep::move("up", MoveTarget::relativeTo("down", up))}),
         "steps[0] (confirm): STOP jumps past movement 'down' that steps[2] (move 'up') is relative to"},
    };
    for (int i = 0; i < int(cases_.size()); ++i) {
      QTest::newRow(cases_[i].name) << i << QString(cases_[i].expected);
    }
  }
  void catchesEachStructuralProblem() {
    QFETCH(int, which);
    QFETCH(QString, expected);
    const auto r = validate(cases_[which].task);
    QVERIFY(!r.ok());
    QVERIFY2(QString::fromStdString(r.error()).contains(expected), r.error().c_str());
  }

  void backwardStopJumpsAreAllowed() {
    const auto r =
        validate(withSteps({kRest, TaskStep::move("a", MoveTarget::relativeTo("rest", {0, 0, 0.1})),
                            TaskStep::confirm("again?", "rest")}));
    QVERIFY2(r.ok(), r.error().c_str());
  }

  void reportsEveryProblemNotJustTheFirst() {
    const auto problems = structuralProblems(
        withSteps({TaskStep::move("a", MoveTarget::relativeTo("b", {0, 0, 0})), TaskStep::confirm("")}));
    QCOMPARE(problems.size(), std::size_t(2));
    const auto joined = validate(
        withSteps({TaskStep::move("a", MoveTarget::relativeTo("b", {0, 0, 0})), TaskStep::confirm("")}));
    QVERIFY(joined.error().find("; ") != std::string::npos);
  }

  void preflightNamesMissingPosesAndObjects() {
    TaskContext context = drinkingContext();
    context.poses.erase("mouth");
    context.poses["rest"][1] = std::numeric_limits<double>::quiet_NaN();
    context.objects.clear();
    const auto problems = preflightProblems(drinkingTask(), context);
    QCOMPARE(problems.size(), std::size_t(4));  // above_object, object, mouth, rest
    const auto r = validate(drinkingTask(), context);
    QVERIFY(!r.ok());
    QVERIFY(r.error().find("steps[4] (move 'mouth'): pose 'mouth' has not been taught") != std::string::npos);
    QVERIFY(r.error().find("steps[0] (move 'above_object'): object 'cup' is not tracked") !=
            std::string::npos);
    QVERIFY(r.error().find("pose 'rest' has non-finite angles") != std::string::npos);
    QVERIFY(validate(drinkingTask()).ok());  // structure alone is still fine
  }

  void namesAreIdentifiers() {
    QVERIFY(isValidName("above_object"));
    QVERIFY(isValidName("touch-body-2"));
    QVERIFY(!isValidName(""));
    QVERIFY(!isValidName("a b"));
    QVERIFY(!isValidName("tasse\xc3\xa4"));
  }

 private:
  struct Case {
    const char* name;
    TaskDefinition task;
    const char* expected;
  };
  std::vector<Case> cases_;
};

QTEST_GUILESS_MAIN(TstTaskValidation)
#include "tst_task_validation.moc"
