// GazeSelection: the paper's flow START -> confirm -> target -> confirm, cancelling at each step, GO/STOP
// questions, and the emergency icon that acts on its own shorter dwell in every state with no
// confirmation. Driven by gaze samples with explicit times, like a 50 Hz tracker.
#include "engine/gaze/gaze_layout.h"
#include "engine/gaze/gaze_selection.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace reachstim::gaze;

namespace {

constexpr double kPeriod = 0.02;

SelectionSettings settings() {
  SelectionSettings s;
  s.dispersion = 0.05;
  s.dwell_s = 1.0;
  s.emergency_dwell_s = 0.4;
  s.max_gap_s = 0.2;
  return s;
}

std::vector<Target> layoutWithWorkspace() {
  std::vector<Target> targets = controlTargets();
  targets.push_back({"cup", TargetKind::Object, Rect{0.18, 0.30, 0.14, 0.14}});
  targets.push_back({"mouth", TargetKind::BodySpot, Rect{0.60, 0.25, 0.12, 0.12}});
  targets.push_back({"rest", TargetKind::Action, Rect{0.75, 0.60, 0.15, 0.12}});
  return targets;
}

// The gaze of a user, with its own clock.
struct User {
  explicit User(GazeSelection& s) : selection(s) {}
  GazeSelection& selection;
  double t = 0.0;
  std::vector<Intent> intents;

  // Looks at the centre of `r` for `seconds`; returns the intents that arrived meanwhile.
  std::vector<Intent> look(const Rect& r, double seconds) {
    return lookAt(r.x + r.w / 2, r.y + r.h / 2, seconds);
  }
  std::vector<Intent> lookAt(double x, double y, double seconds) {
    std::vector<Intent> got;
    const int n = static_cast<int>(std::lround(seconds / kPeriod));
    for (int i = 0; i < n; ++i) {
      if (auto intent = selection.addSample(GazeSample{t, x, y, true})) {
        got.push_back(*intent);
      }
      t = std::round((t + kPeriod) * 1000.0) / 1000.0;
    }
    intents.insert(intents.end(), got.begin(), got.end());
    return got;
  }
  const Target& target(const char* id) const {
    for (const Target& t : selection.targets()) {
      if (t.id == id) {
        return t;
      }
    }
    qFatal("no target %s", id);
  }
};

}  // namespace

class TstGazeSelection : public QObject {
  Q_OBJECT
 private slots:
  void fullFlowStartConfirmTargetConfirm() {
    GazeSelection s(settings());
    QVERIFY(s.setTargets(layoutWithWorkspace()));
    User u(s);
    QCOMPARE(s.state(), SelectionState::Standby);

    QVERIFY(u.look(kStartRect, 0.98).empty());  // just short of the dwell
    QCOMPARE(s.state(), SelectionState::Standby);
    QVERIFY(u.look(kStartRect, 0.04).empty());  // START selected: no intent yet, a question
    QCOMPARE(s.state(), SelectionState::ConfirmingStart);
    QCOMPARE(QString::fromStdString(s.pendingTarget()->id), QString(kStartId));

    auto got = u.look(kConfirmRect, 1.1);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Start);
    QCOMPARE(s.state(), SelectionState::Workspace);

    QVERIFY(u.look(u.target("cup").rect, 1.1).empty());
    QCOMPARE(s.state(), SelectionState::ConfirmingTarget);
    QCOMPARE(QString::fromStdString(s.pendingTarget()->id), QString("cup"));

    got = u.look(kConfirmRect, 1.1);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::TargetChosen);
    QCOMPARE(QString::fromStdString(got[0].target_id), QString("cup"));
    QCOMPARE(s.state(), SelectionState::Busy);
    QVERIFY(s.pendingTarget() == nullptr);
  }

  void confirmingNeedsAFreshDwellOnTheConfirmIcon() {
    // The gaze that selected START rests where CONFIRM will not be; even a gaze resting on the
    // CONFIRM spot since before the question must dwell again after the question appears.
    GazeSelection s(settings());
    std::vector<Target> targets = controlTargets();
    for (Target& t : targets) {
      if (t.kind == TargetKind::Confirm) {
        t.rect = kStartRect;  // a layout where CONFIRM appears exactly where START was
      }
    }
    QVERIFY(s.setTargets(targets));
    User u(s);
    u.look(kStartRect, 1.02);
    QCOMPARE(s.state(), SelectionState::ConfirmingStart);
    QVERIFY(u.look(kStartRect, 0.98).empty());
    QCOMPARE(u.look(kStartRect, 0.04).size(), std::size_t(1));
  }

  void losingTheTrackerCancelsThePendingSelection() {
    GazeSelection s(settings());
    QVERIFY(s.setTargets(layoutWithWorkspace()));
    User u(s);
    u.look(kStartRect, 1.02);
    QCOMPARE(s.state(), SelectionState::ConfirmingStart);
    auto lost = s.trackerLost(u.t);
    QVERIFY(lost && lost->kind == IntentKind::Cancelled);
    QCOMPARE(QString::fromStdString(lost->target_id), QString(kStartId));
    QCOMPARE(s.state(), SelectionState::Standby);

    u.look(kStartRect, 1.02);
    u.look(kConfirmRect, 1.02);
    u.look(u.target("cup").rect, 1.02);
    QCOMPARE(s.state(), SelectionState::ConfirmingTarget);
    u.look(kConfirmRect, 0.6);  // most of the confirm dwell, then the tracker goes
    lost = s.trackerLost(u.t);
    QVERIFY(lost && lost->kind == IntentKind::Cancelled);
    QCOMPARE(QString::fromStdString(lost->target_id), QString("cup"));
    QCOMPARE(s.state(), SelectionState::Workspace);
    QVERIFY(s.pendingTarget() == nullptr);

    // Nothing pending: no intent, but the dwell under way is forgotten.
    u.look(u.target("cup").rect, 0.9);
    QVERIFY(!s.trackerLost(u.t));
    QCOMPARE(s.state(), SelectionState::Workspace);
    QVERIFY(u.look(u.target("cup").rect, 0.9).empty());  // would have completed without the loss
    QCOMPARE(s.state(), SelectionState::Workspace);
  }

  void cancelReturnsOneStep() {
    GazeSelection s(settings());
    QVERIFY(s.setTargets(layoutWithWorkspace()));
    User u(s);
    u.look(kStartRect, 1.02);
    auto got = u.look(kCancelRect, 1.02);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Cancelled);
    QCOMPARE(QString::fromStdString(got[0].target_id), QString(kStartId));
    QCOMPARE(s.state(), SelectionState::Standby);

    u.look(kStartRect, 1.02);
    u.look(kConfirmRect, 1.02);
    u.look(u.target("mouth").rect, 1.02);
    QCOMPARE(s.state(), SelectionState::ConfirmingTarget);
    got = u.look(kCancelRect, 1.02);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Cancelled);
    QCOMPARE(QString::fromStdString(got[0].target_id), QString("mouth"));
    QCOMPARE(s.state(), SelectionState::Workspace);

    got = u.look(kCancelRect, 1.02);  // in the workspace CANCEL goes back to standby
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Cancelled);
    QVERIFY(got[0].target_id.empty());
    QCOMPARE(s.state(), SelectionState::Standby);
  }

  void onlyTheCurrentStatesTargetsAreSelectable() {
    GazeSelection s(settings());
    QVERIFY(s.setTargets(layoutWithWorkspace()));
    User u(s);
    QVERIFY(u.look(u.target("cup").rect, 3.0).empty());  // standby: the workspace is not there
    QVERIFY(u.look(kConfirmRect, 3.0).empty());
    QVERIFY(u.look(kGoRect, 3.0).empty());
    QCOMPARE(s.state(), SelectionState::Standby);
    s.showBusy();
    QVERIFY(u.look(kStartRect, 3.0).empty());
    QVERIFY(u.look(u.target("cup").rect, 3.0).empty());
    QCOMPARE(s.state(), SelectionState::Busy);
  }

  void goStopQuestions() {
    GazeSelection s(settings());
    User u(s);
    QVERIFY(s.askGoStop());
    QCOMPARE(s.state(), SelectionState::Question);
    QVERIFY(u.look(kGoRect, 0.98).empty());
    auto got = u.look(kGoRect, 0.04);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Answer);
    QVERIFY(got[0].go);
    QCOMPARE(s.state(), SelectionState::Busy);

    QVERIFY(s.askGoStop());
    got = u.look(kStopRect, 1.02);
    QCOMPARE(got.size(), std::size_t(1));
    QCOMPARE(got[0].kind, IntentKind::Answer);
    QVERIFY(!got[0].go);
  }

  void emergencyInEveryStateWithoutConfirmation() {
    const SelectionState states[] = {SelectionState::Standby,
                                     SelectionState::ConfirmingStart,
                                     SelectionState::Workspace,
                                     SelectionState::ConfirmingTarget,
                                     SelectionState::Busy,
                                     SelectionState::Question,
                                     SelectionState::EmergencyStopped};
    for (SelectionState wanted : states) {
      GazeSelection s(settings());
      QVERIFY(s.setTargets(layoutWithWorkspace()));
      User u(s);
      switch (wanted) {
        case SelectionState::ConfirmingStart:
          u.look(kStartRect, 1.02);
          break;
        case SelectionState::Workspace:
          s.showWorkspace();
          break;
        case SelectionState::ConfirmingTarget:
          s.showWorkspace();
          u.look(u.target("rest").rect, 1.02);
          break;
        case SelectionState::Busy:
          s.showBusy();
          break;
        case SelectionState::Question:
          s.askGoStop();
          break;
        case SelectionState::EmergencyStopped:
          s.enterEmergencyStopped();
          break;
        default:
          break;
      }
      QCOMPARE(s.state(), wanted);
      QVERIFY2(u.look(kEmergencyRect, 0.38).empty(), name(wanted));  // shorter dwell, still a dwell
      auto got = u.look(kEmergencyRect, 0.04);
      QVERIFY2(got.size() == 1, name(wanted));
      QCOMPARE(got[0].kind, IntentKind::EmergencyStop);
      QCOMPARE(s.state(), SelectionState::EmergencyStopped);  // no confirm step
    }
  }

  void emergencyStoppedIsLeftOnlyByStandby() {
    GazeSelection s(settings());
    User u(s);
    s.enterEmergencyStopped();
    QVERIFY(!s.showWorkspace());
    QVERIFY(!s.showBusy());
    QVERIFY(!s.askGoStop());
    QVERIFY(u.look(kStartRect, 3.0).empty());
    QCOMPARE(s.state(), SelectionState::EmergencyStopped);
    s.showStandby();
    QCOMPARE(s.state(), SelectionState::Standby);
  }

  void aFixationOnNothingIsConsumed() {
    GazeSelection s(settings());
    User u(s);
    // A fixation just left of START is reported on nothing and forgotten, so a small drift onto START
    // (within the dispersion, no new fixation by I-DT) still selects it after a while.
    u.lookAt(kStartRect.x - 0.01, kStartRect.y + 0.1, 1.5);
    QCOMPARE(s.state(), SelectionState::Standby);
    u.lookAt(kStartRect.x + 0.01, kStartRect.y + 0.1, 2.0);
    QCOMPARE(s.state(), SelectionState::ConfirmingStart);
  }

  void dwellFeedbackFollowsTheGaze() {
    GazeSelection s(settings());
    User u(s);
    QVERIFY(s.dwell().target == nullptr);
    u.look(kStartRect, 0.52);  // samples at 0.00 .. 0.50
    DwellFeedback d = s.dwell();
    QVERIFY(d.target != nullptr);
    QCOMPARE(d.target->kind, TargetKind::Start);
    QVERIFY(std::abs(d.fraction - 0.5) < 1e-9);
    u.look(kEmergencyRect, 0.22);  // 0.20 s of a 0.4 s dwell
    d = s.dwell();
    QCOMPARE(d.target->kind, TargetKind::Emergency);
    QVERIFY(std::abs(d.fraction - 0.5) < 1e-9);
  }

  void blinkOnATargetDoesNotBreakTheDwell() {
    GazeSelection s(settings());
    User u(s);
    u.look(kStartRect, 0.5);
    for (int i = 0; i < 5; ++i) {  // 100 ms blink
      QVERIFY(!s.addSample(GazeSample{u.t, 0, 0, false}));
      u.t = std::round((u.t + kPeriod) * 1000.0) / 1000.0;
    }
    u.look(kStartRect, 0.42);
    QCOMPARE(s.state(), SelectionState::ConfirmingStart);
  }

  void layoutsWithoutEmergencyAreRefused() {
    GazeSelection s(settings());
    QVERIFY(!s.setTargets({{"start", TargetKind::Start, kStartRect}}));
    QCOMPARE(s.targets().size(), controlTargets().size());
  }

  void settingsAreClamped() {
    GazeSelection s;
    SelectionSettings wanted = settings();
    wanted.dwell_s = 0.3;
    wanted.emergency_dwell_s = 0.8;
    s.setSettings(wanted);
    QCOMPARE(s.settings().emergency_dwell_s, 0.3);
  }
};

QTEST_GUILESS_MAIN(TstGazeSelection)
#include "tst_gaze_selection.moc"
