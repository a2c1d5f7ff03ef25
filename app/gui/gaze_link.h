#pragma once
// Wires the gaze screen (widgets/gaze, the mouse as the gaze until a tracker exists) to the trial and the
// emergency stop: what the task asks becomes what the screen offers (START, GO/STOP for questions and hand
// actions, busy while the arm moves, emergency-stopped), and the user's selections become task commands.
// The emergency icon is not handled here: the main window raises the stop from it (EStopSource::GazeIcon)
// like from its button and keys, directly, never through the task.
//
// Threading: GUI thread only.

#include "app/gui/session_controller.h"
#include "app/gui/trial_session.h"
#include "app/settings/app_settings.h"

#include <QObject>

namespace reachstim {
class GazeScreen;
}

namespace reachstim::gui {

class GazeLink : public QObject {
  Q_OBJECT
 public:
  // GUI thread. All three must outlive the link.
  GazeLink(GazeScreen& screen, TrialSession& trials, SessionController& controller,
           const settings::AppSettings& settings, QObject* parent = nullptr);

  // GUI thread. Brings the screen in line with the task's current question.
  void sync();

 private:
  GazeScreen& screen_;
  TrialSession& trials_;
  SessionController& controller_;
  int shown_ = -1;  // what the screen shows now (a tasks::Question, or kEmergency)
};

}  // namespace reachstim::gui
