#pragma once
// The session's second step: choose a task, run it, pause, abort, see the current step and what the user
// is asked, and answer in the user's place (or let the virtual patient's simulated user answer).
//
// Threading: GUI thread only.

#include "app/gui/trial_controller.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace reachstim::gui {

class TrialPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread. `seed` places the objects of every trial started here.
  TrialPanel(TrialController& trials, std::uint64_t seed, QWidget* parent = nullptr);

  // GUI thread. Refreshes every label and button from the session.
  void refresh();
  // GUI thread. The user chose `task` on the gaze screen: run it with the user answering (no simulated
  // user), as Run would.
  void runFromGaze(const QString& task);
  // GUI thread. Chooses the task by its name ("drinking"; the list shows titles); false when it has none.
  bool selectTask(const QString& name);
  // GUI thread. For tests and the screenshot tool.
  QComboBox* taskCombo() const { return task_; }
  QCheckBox* simulatedUserBox() const { return simulatedUser_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* pauseButton() const { return pause_; }
  QPushButton* abortButton() const { return abort_; }

 signals:
  // GUI thread. The therapist asked for the gaze screen.
  void gazeScreenRequested();
  // GUI thread. A message for the status bar.
  void message(const QString& text);

 private:
  void onRun();

  TrialController& trials_;
  std::uint64_t seed_;
  QComboBox* task_ = nullptr;
  QCheckBox* simulatedUser_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* pause_ = nullptr;
  QPushButton* abort_ = nullptr;
  QPushButton* startAnswer_ = nullptr;
  QPushButton* go_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* hand_ = nullptr;
  QPushButton* gaze_ = nullptr;
  QLabel* setup_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* asked_ = nullptr;
  QLabel* pauseNote_ = nullptr;
};

}  // namespace reachstim::gui
