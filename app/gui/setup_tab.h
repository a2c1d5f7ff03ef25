#pragma once
// The session's first step: the calibration wizard embedded in the main window (so the emergency stop
// stays in view), or, once it has finished, what it produced, with "run it again" and "load an earlier
// set-up" (calibration.json).
//
// Threading: GUI thread only.

#include "app/gui/setup_wizard.h"
#include "app/gui/trial_controller.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QStackedWidget;

namespace reachstim::gui {

class SetupTab : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  SetupTab(SetupController& setup, TrialController& trials, const QString& exportDir,
           QWidget* parent = nullptr);
  SetupWizard* wizard() const { return wizard_; }
  // GUI thread. Reads calibration.json into the trials' set-up.
  Result<bool> loadCalibration(const QString& path);
  // GUI thread. Uses `setup` (e.g. the patient's last good calibration from the database) instead of the
  // wizard; `description` says where it came from.
  void useSetup(const bedside::SetupResult& setup, const QString& description);
  // GUI thread. Whether "Use last good calibration" can be offered (the patient has one).
  void setLastGoodAvailable(bool available);
  QPushButton* lastGoodButton() const { return lastGood_; }

 signals:
  void message(const QString& text);
  // The set-up (from the wizard or a file) is ready for trials.
  void setupReady();
  // The therapist asked for the patient's last good calibration instead of the wizard.
  void lastGoodCalibrationRequested();

 private:
  void showDone(const QString& text);

  SetupController& setup_;
  TrialController& trials_;
  SetupWizard* wizard_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  QLabel* done_ = nullptr;
  QPushButton* lastGood_ = nullptr;
};

}  // namespace reachstim::gui
