#pragma once
// The header's recording part: the database state ("Recording into …" / "Not recording: …"), the patient
// and session with the button that opens the session dialog, the trial being recorded (samples written,
// records lost), a notice about trials an earlier run left interrupted, and, after a failed write, the
// therapist's choice: "Stop at the end of this movement" (the default) or "Stop now". Nothing modal, so the
// emergency stop stays in reach. It shows GuiRecording's view and forwards the therapist's choices.
//
// Threading: GUI thread only.

#include "app/gui/gui_recording.h"
#include "widgets/indicators/elided_label.h"

#include <QWidget>

class QFrame;
class QLabel;
class QPushButton;

namespace reachstim::gui {

class SessionDialog;

class RecordingPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread. `recording` must outlive the panel.
  explicit RecordingPanel(GuiRecording& recording, QWidget* parent = nullptr);

  // GUI thread. Opens (or raises) the non-modal session dialog.
  void openSessionDialog();

  // GUI thread. The parts, for tests.
  QLabel* databaseLabel() const { return database_; }
  QLabel* patientLabel() const { return patient_; }
  QLabel* trialLabel() const { return trial_; }
  QLabel* noticeLabel() const { return notice_; }
  QPushButton* sessionButton() const { return session_; }
  QFrame* failureBox() const { return failure_; }
  QLabel* failureLabel() const { return failureText_; }
  QPushButton* stopAtEndButton() const { return stopAtEnd_; }
  QPushButton* stopNowButton() const { return stopNow_; }
  SessionDialog* sessionDialog() const { return dialog_; }

 private:
  void showView();

  GuiRecording& recording_;
  ElidedLabel* database_ = nullptr;
  ElidedLabel* patient_ = nullptr;
  QLabel* trial_ = nullptr;
  QLabel* notice_ = nullptr;
  QPushButton* session_ = nullptr;
  QFrame* failure_ = nullptr;
  QLabel* failureText_ = nullptr;
  QPushButton* stopAtEnd_ = nullptr;
  QPushButton* stopNow_ = nullptr;
  SessionDialog* dialog_ = nullptr;
};

}  // namespace reachstim::gui
