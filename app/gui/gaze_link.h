#pragma once
// Wires the gaze screen (widgets/gaze, the mouse as the gaze until a tracker exists) to the trial and the
// emergency stop: what the task asks becomes what the screen offers (START, GO/STOP for questions and hand
// actions, busy while the arm moves, emergency-stopped), and the user's selections become task commands.
// With no trial running, START opens the workspace and the confirmed choice there starts the task that
// goes to it (task_files::taskForGazeTarget: the cup starts drinking), as in Klauer et al. 2014, 2.1; the
// user has then already said START, so the task's own START question is answered for them.
// With an eye tracker (a GazeSource) its samples are the gaze while it tracks, and the mouse is the gaze
// while it does not (before its first sample, and after it was lost). Losing it cancels the selection
// awaiting confirmation, and the status bar says so. The icon stays reachable by a mouse click and the
// main window's keys whatever the gaze source.
// The emergency icon is not handled here: the main window raises the stop from it (EStopSource::GazeIcon)
// like from its button and keys, directly, never through the task.
//
// Threading: GUI thread only.

#include "app/gui/bedside_controller.h"
#include "app/gui/trial_controller.h"
#include "app/settings/app_settings.h"
#include "devices/interfaces/gaze_source.h"

#include <QObject>

namespace reachstim {
class GazeScreen;
}

namespace reachstim::gui {

class GazeLink : public QObject {
  Q_OBJECT
 public:
  // GUI thread. All three must outlive the link.
  // `source` is the eye tracker (null: the mouse); it must outlive the link too.
  GazeLink(GazeScreen& screen, TrialController& trials, BedsideController& controller,
           const settings::AppSettings& settings, GazeSource* source = nullptr, QObject* parent = nullptr);

  // GUI thread. Brings the screen in line with the task's current question.
  void sync();

 signals:
  // GUI thread. The user chose a workspace target that starts `task` (the owner runs it).
  void taskRequested(const QString& task);
  // GUI thread. A message for the therapist's status bar.
  void message(const QString& text);

 private:
  void onStart();
  void pollTracker();
  void onTargetChosen(const QString& id);

  GazeScreen& screen_;
  TrialController& trials_;
  BedsideController& controller_;
  int shown_ = -1;              // what the screen shows now (a tasks::Question, or kEmergency)
  bool startedByGaze_ = false;  // the running task was chosen on the screen: answer its START question
  GazeSource* source_ = nullptr;
  GazeSourceState trackerState_ = GazeSourceState::Connecting;
};

}  // namespace reachstim::gui
