#pragma once
// The eye-tracker screen's selection logic (Klauer et al. 2014, section 2.1) as a state machine fed
// with gaze samples: what may be selected in each state, the confirm/cancel step after each selection,
// GO/STOP questions, and the emergency icon that is selectable in every state, needs no confirmation
// and has a shorter dwell. It emits intents; what they do is the caller's business.
//
// States (SelectionState) and what is selectable besides EMERGENCY:
//   Standby           START. Fixating it -> ConfirmingStart.
//   ConfirmingStart   CONFIRM -> intent Start, Workspace.  CANCEL -> intent Cancelled, Standby.
//   Workspace         objects, body spots, actions -> ConfirmingTarget; CANCEL -> intent Cancelled
//                     (empty id), Standby.
//   ConfirmingTarget  CONFIRM -> intent TargetChosen(id), Busy.  CANCEL -> intent Cancelled(id), Workspace.
//   Busy              nothing (the system is moving the arm).
//   Question          GO / STOP -> intent Answer(go), Busy. The answer is itself the confirmation the
//                     system asked for, so it takes no second step (paper: "reply by fixating").
//   EmergencyStopped  nothing; EMERGENCY still re-sends its intent. Only showStandby() leaves it, which
//                     the caller does after the therapist's explicit reset.
// EMERGENCY fixated (emergency_dwell_s) in any state -> intent EmergencyStop, EmergencyStopped.
// Every state change forgets the current fixation: what the user must look at next is new on the
// screen, so its dwell starts when they look at it, never earlier.
//
// Mapping onto tasks::Question: Start -> showStandby(); GoStop and HandAction -> askGoStop() (GO = done);
// None while a movement runs -> showBusy(). ConfirmCancel is answered on this screen already (the
// confirm step), so the caller answers it with Go when it forwards Start/TargetChosen.
//
// Threading: one owner thread (the GUI thread or a gaze receiver). setTargets() allocates; the other
// methods allocate only for the id string of an intent they return.

#include "engine/gaze/fixation_detector.h"
#include "engine/gaze/gaze_target.h"

#include <optional>
#include <string>
#include <vector>

namespace reachstim::gaze {

enum class SelectionState {
  Standby,
  ConfirmingStart,
  Workspace,
  ConfirmingTarget,
  Busy,
  Question,
  EmergencyStopped,
};

enum class IntentKind {
  Start,          // START was selected and confirmed
  TargetChosen,   // a workspace target was selected and confirmed (target_id)
  Answer,         // GO (go = true) or STOP to a question
  Cancelled,      // a pending selection was cancelled (target_id; empty when leaving the workspace)
  EmergencyStop,  // the emergency icon was fixated
};

struct Intent {
  IntentKind kind = IntentKind::Start;
  std::string target_id;
  bool go = false;      // Answer only
  double time_s = 0.0;  // the sample that completed the fixation
};

struct SelectionSettings {
  double dispersion = 0.06;        // normalised screen units (x range + y range)
  double dwell_s = 1.0;            // the user-set dwell for every target but EMERGENCY
  double emergency_dwell_s = 0.5;  // never longer than dwell_s (clamped)
  double max_gap_s = 0.2;          // blinks up to this long do not break a fixation
};

// Which target the gaze rests on now and how much of its dwell has passed (0..1), for feedback.
struct DwellFeedback {
  const Target* target = nullptr;  // nullptr: not on a selectable target
  double fraction = 0.0;
};

class GazeSelection {
 public:
  // Owner thread. Starts in Standby with the fixed controls of gaze_layout.h and no workspace.
  explicit GazeSelection(const SelectionSettings& settings = {});

  // Owner thread; allocates. Replaces every target (controls and workspace). Refused (false, nothing
  // changes) without an Emergency target. A pending target that is gone returns to Workspace.
  bool setTargets(std::vector<Target> targets);
  // Owner thread. Applies clamped settings and forgets the current fixation.
  void setSettings(const SelectionSettings& settings);

  // Owner thread. Feeds one gaze sample; returns the intent this sample completed, if any.
  std::optional<Intent> addSample(const GazeSample& sample);

  // Owner thread. The caller's view of the task: each returns false (no change) in EmergencyStopped,
  // except showStandby(), which is the way out of it.
  void showStandby();
  bool showWorkspace();
  bool showBusy();
  bool askGoStop();
  // Owner thread. An emergency stop raised elsewhere (button, key, UDP): show it here too.
  void enterEmergencyStopped();
  // Owner thread. The eye tracker was lost: a selection awaiting confirmation is cancelled (intent
  // Cancelled with its id; ConfirmingStart -> Standby, ConfirmingTarget -> Workspace) and any dwell under
  // way is forgotten. Nothing changes in the other states; nothing is returned then.
  std::optional<Intent> trackerLost(double time_s);

  // Owner thread (all queries).
  SelectionState state() const { return state_; }
  const SelectionSettings& settings() const { return settings_; }
  const std::vector<Target>& targets() const { return targets_; }
  bool selectable(const Target& target) const;  // in the current state
  const Target* pendingTarget() const;          // START or the workspace target awaiting confirmation
  DwellFeedback dwell() const;

 private:
  void setState(SelectionState next);
  const Target* hit(double x, double y, bool emergency) const;
  std::optional<Intent> select(const Target& target, double time_s);

  SelectionSettings settings_;
  FixationDetector detector_;
  FixationDetector emergency_detector_;
  std::vector<Target> targets_;
  SelectionState state_ = SelectionState::Standby;
  int pending_ = -1;  // index into targets_
};

// Log names ("standby", "confirming_target", ..., "target_chosen"). Not toString(): QTest would find it
// by ADL for QCOMPARE messages and free the literal. Any thread; real-time safe.
const char* name(SelectionState state);
const char* name(IntentKind kind);

}  // namespace reachstim::gaze
