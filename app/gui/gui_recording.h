#pragma once
// What the GUI records, and when (app/gui/README.md "Recording"): it ties the session's trials and set-up
// to the database. Each trial TrialController starts is recorded while it runs (TrialRecording) and closed
// with its movements and outcome when it ends; the wizard's result is stored as a calibration of the current
// session; the patient's last good calibration can start a set-up. When a write fails mid-trial it asks the
// therapist (through writeFailed(); the panel shows the choice, non-modal, so the emergency stop stays in
// reach) to stop at the end of the movement (pause: the trial holds at the next question) or now (abort).
//
// Threading: GUI thread only.

#include "app/gui/bedside_controller.h"
#include "app/gui/session_records.h"
#include "app/gui/setup_controller.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_recording.h"

#include <QObject>
#include <QString>

#include <memory>

namespace reachstim::gui {

// What the header shows about recording (a model: the panel only displays it).
struct RecordingView {
  bool open = false;       // the database is open: trials are recorded
  QString database;        // "Recording into FILE" or "Not recording: why"
  QString patientSession;  // the patient and session, or that none is chosen
  QString trial;           // the trial being recorded (written, lost), or the last one stored
  QString notice;          // trials of an earlier run found interrupted (shown until the next trial)
  bool failure = false;    // a write failed: the therapist chooses how to stop
  QString failureText;
  bool lastGoodAvailable = false;  // "Use last good calibration" can be offered
};

class GuiRecording : public QObject {
  Q_OBJECT
 public:
  // GUI thread. The references must outlive this object; `records` decides whether trials are recorded.
  GuiRecording(SessionRecords& records, BedsideController& controller, TrialController& trials,
               SetupController& setup, QObject* parent = nullptr);
  ~GuiRecording() override;

  // GUI thread.
  const RecordingView& view() const { return view_; }
  SessionRecords& records() { return records_; }
  // GUI thread. The recording of the trial running or last run (null before the first and when the
  // database is not open).
  const TrialRecording* current() const { return recording_.get(); }

  // GUI thread. The session dialog's result; refused while a trial runs.
  Result<bool> startSession(const SessionForm& form);
  // GUI thread. The therapist's answer after a failed write. Stop at the end of the movement: the trial
  // pauses (holds at its next question, nothing stimulated); stop now: the trial is aborted.
  void stopAtEndOfMovement();
  void stopNow();

 signals:
  // GUI thread. view() changed.
  void viewChanged();
  // GUI thread. A sentence for the status bar.
  void message(const QString& text);

 private:
  void onTrialStarted();
  void onTrialFinished(const trials::TrialRecord& record);
  void onSetupFinished(const bedside::SetupResult& setup);
  void onWriteFailed(const QString& message);
  void refresh();
  QString liveTrialText() const;

  SessionRecords& records_;
  BedsideController& controller_;
  TrialController& trials_;
  std::unique_ptr<TrialRecording> recording_;
  QString lastStored_;
  bool lastGood_ = false;
  QString notice_;  // trials an earlier run left interrupted (until the next trial)
  bool failure_ = false;
  QString failureText_;  // the patient has a good calibration (read when the records change)
  RecordingView view_;
};

}  // namespace reachstim::gui
