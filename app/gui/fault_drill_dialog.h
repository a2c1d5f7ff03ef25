#pragma once
// "Training > Fault drill": a therapist in training breaks the virtual patient on purpose and sees how
// ReachStim reacts. The form picks one of the faults of `reachstim-cli trial --fault` (docs/SAFETY.md
// "Faults from the command line"), its joint or torque, and a delay; Arm sends it, as the same KIND@T text
// and parser, to the bedside's fault drill, which the session loop injects before the activity's tick,
// whatever runs (a wizard step or a trial). What happened is listed here and in the status bar; the safe
// state and its cause are in the header, as for any fault. Non-modal, so the emergency stop stays in
// reach. Only offered when the backend can break on request (BedsideController::faultDrillAvailable()).
//
// Threading: GUI thread only.

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QPlainTextEdit;
class QPushButton;

namespace reachstim::gui {

class BedsideController;

class FaultDrillDialog : public QDialog {
  Q_OBJECT
 public:
  // GUI thread. The controller must outlive the dialog.
  explicit FaultDrillDialog(BedsideController& controller, QWidget* parent = nullptr);

  // GUI thread. The fault as the form describes it, "KIND[:JOINT[:NM]]@DELAY" (parseFaultSpec's text).
  QString faultText() const;
  // GUI thread. Chooses a fault by its command-line name ("brake_open"); false when there is none.
  bool selectKind(const QString& kind);
  // GUI thread. Chooses the joint by its name ("theta_u"); false when there is none.
  bool selectJoint(const QString& joint);

  // GUI thread. The fields, for tests and the screenshot tool.
  QComboBox* kindBox() const { return kind_; }
  QComboBox* jointBox() const { return joint_; }
  QDoubleSpinBox* torqueBox() const { return torque_; }
  QDoubleSpinBox* delayBox() const { return delay_; }
  QPushButton* armButton() const { return arm_; }
  QPushButton* repairButton() const { return repair_; }
  // GUI thread. What the drill did so far, one line each.
  QString logText() const;

 signals:
  // GUI thread. A line for the status bar.
  void message(const QString& text);

 private:
  void updateFields();
  void onArm();
  void note(const QString& text);

  BedsideController& controller_;
  QComboBox* kind_ = nullptr;
  QComboBox* joint_ = nullptr;
  QDoubleSpinBox* torque_ = nullptr;
  QDoubleSpinBox* delay_ = nullptr;
  QPushButton* arm_ = nullptr;
  QPushButton* repair_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
};

}  // namespace reachstim::gui
