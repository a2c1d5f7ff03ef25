#pragma once
// The therapist picks or creates the patient by pseudonymised code (no name; optional free text) and
// starts a session: therapist, exoskeleton and electrode set-up notes; the date is today's. Non-modal, so
// the emergency stop stays in reach. It only collects the form: SessionRecords does the work.
//
// Threading: GUI thread only.

#include "app/gui/session_records.h"

#include <QDialog>

class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace reachstim::gui {

class SessionDialog : public QDialog {
  Q_OBJECT
 public:
  // GUI thread.
  explicit SessionDialog(QWidget* parent = nullptr);

  // GUI thread.
  SessionForm form() const;
  void setForm(const SessionForm& form);
  // GUI thread. Shows why the last attempt was refused (the dialog stays open).
  void showError(const QString& text);

  // GUI thread. The fields, for tests and the screenshot tool.
  QLineEdit* codeEdit() const { return code_; }
  QPlainTextEdit* patientNotesEdit() const { return notes_; }
  QLineEdit* therapistEdit() const { return therapist_; }
  QPlainTextEdit* exoskeletonEdit() const { return exoskeleton_; }
  QPlainTextEdit* electrodeEdit() const { return electrodes_; }

 signals:
  // GUI thread. "Start session" was pressed with a code.
  void sessionRequested(const gui::SessionForm& form);

 private:
  QLineEdit* code_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  QLineEdit* therapist_ = nullptr;
  QPlainTextEdit* exoskeleton_ = nullptr;
  QPlainTextEdit* electrodes_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace reachstim::gui
