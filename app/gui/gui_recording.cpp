#include "app/gui/gui_recording.h"

#include "app/gui/task_texts.h"

#include <QFileInfo>

namespace reachstim::gui {

GuiRecording::GuiRecording(SessionRecords& records, BedsideController& controller, TrialController& trials,
                           SetupController& setup, QObject* parent)
    : QObject(parent), records_(records), controller_(controller), trials_(trials) {
  trials_.setRecording(records_.isOpen());
  if (records_.interruptedTrials() > 0) {
    notice_ = tr("%n trial(s) of an earlier run was interrupted and kept (marked interrupted).", "",
                 records_.interruptedTrials());
  }
  connect(&trials_, &TrialController::trialStarted, this, &GuiRecording::onTrialStarted);
  connect(&trials_, &TrialController::trialFinished, this, &GuiRecording::onTrialFinished);
  connect(&setup, &SetupController::finished, this, &GuiRecording::onSetupFinished);
  connect(&records_, &SessionRecords::changed, this, [this] {
    auto last = records_.lastGoodCalibration();
    lastGood_ = last && last->has_value();
    refresh();
  });
  connect(&controller_, &BedsideController::drained, this, [this] {
    if (recording_ && recording_->recording()) {
      refresh();  // the written and lost counts
    }
  });
  refresh();
}

GuiRecording::~GuiRecording() = default;

Result<bool> GuiRecording::startSession(const SessionForm& form) {
  if (trials_.running()) {
    return Error{"a trial is running: a new session starts after it"};
  }
  auto started = records_.startSession(form);
  if (!started) {
    return started;
  }
  const QString session =
      tr("Session %1 of patient %2 started.").arg(records_.sessionId()).arg(records_.patient()->code);
  if (controller_.beginSessionDay(records_.session()->date, records_.earlierSessions())) {
    emit message(session + " " +
                 tr("The virtual patient is as on %1 after %n earlier session(s): electrodes placed "
                    "again, the day's fatigue, the training so far.",
                    "", records_.earlierSessions())
                     .arg(records_.session()->date.toString(Qt::ISODate)));
  } else {
    emit message(session);
  }
  return started;
}

void GuiRecording::stopAtEndOfMovement() {
  trials_.setPaused(true);
  failure_ = false;
  emit message(tr("Recording failed: the trial stops at the end of this movement and holds the arm."));
  refresh();
}

void GuiRecording::stopNow() {
  trials_.abort();
  failure_ = false;
  emit message(tr("Recording failed: the trial was stopped now."));
  refresh();
}

void GuiRecording::onTrialStarted() {
  recording_.reset();  // the previous trial's recording (closed when it ended)
  notice_.clear();     // reported once
  if (!records_.isOpen() || !trials_.activity()) {
    refresh();
    return;
  }
  recording_ = std::make_unique<TrialRecording>(records_.recorderStore(), trials_.activity());
  connect(recording_.get(), &TrialRecording::writeFailed, this, &GuiRecording::onWriteFailed);
  storage::TrialStart start;
  start.session_id = records_.sessionId();
  start.subject = controller_.options().subject;  // as the trial's report files name it
  start.trial_number = static_cast<int>(trials_.trials().size()) + 1;
  start.task = QString::fromStdString(trials_.activity()->task().name);
  if (auto id = recording_->begin(start); !id) {
    onWriteFailed(QString::fromStdString(id.error()));
  }
  refresh();
}

void GuiRecording::onTrialFinished(const trials::TrialRecord& record) {
  if (!recording_ || !recording_->recording()) {
    refresh();
    return;
  }
  const std::uint64_t lost = recording_->samplesDropped() + recording_->eventsDropped();
  auto finished = recording_->finish(record.outcome, record.movements, trials_.lastCommanderEvents());
  if (finished) {
    lastStored_ = tr("Trial %1 stored (%2, %3 samples, %4 records lost).")
                      .arg(recording_->trialId())
                      .arg(trialOutcomeText(record.outcome))
                      .arg(recording_->samplesWritten())
                      .arg(lost);
    emit message(lastStored_);
  } else {
    lastStored_ = tr("Trial %1 could not be closed: %2. What was written is kept.")
                      .arg(recording_->trialId())
                      .arg(QString::fromStdString(finished.error()));
    emit message(lastStored_);
  }
  failure_ = false;
  refresh();
}

void GuiRecording::onSetupFinished(const bedside::SetupResult& setup) {
  if (!records_.isOpen()) {
    return;
  }
  auto stored = records_.storeCalibration(setup);
  emit message(stored ? tr("Calibration %1 stored with the session.").arg(*stored)
                      : tr("The calibration was not stored in the database: %1")
                            .arg(QString::fromStdString(stored.error())));
}

void GuiRecording::onWriteFailed(const QString& text) {
  failure_ = trials_.running();
  failureText_ =
      tr("Recording failed: %1. What was recorded so far is kept. Stop the trial at the end of this movement "
         "or now?")
          .arg(text);
  emit message(failureText_);
  refresh();
}

QString GuiRecording::liveTrialText() const {
  if (!recording_) {
    return lastStored_;
  }
  if (!recording_->recording()) {
    return lastStored_;
  }
  QString text = tr("Recording trial %1: %2 samples written, %3 lost.")
                     .arg(recording_->trialId())
                     .arg(recording_->samplesWritten())
                     .arg(recording_->samplesDropped() + recording_->eventsDropped());
  if (recording_->failed()) {
    text += " " + tr("Writes are failing and are retried.");
  } else if (recording_->waitingForServer()) {
    // Not a failure: the trial goes on safely and nothing is lost unless the memory backlog fills.
    text += " " + tr("The database server is unreachable: the samples wait in memory and are written when "
                     "it is back.");
  }
  return text;
}

void GuiRecording::refresh() {
  RecordingView next;
  next.notice = notice_;
  next.failure = failure_;
  next.failureText = failureText_;
  next.open = records_.isOpen();
  next.database = next.open ? tr("Recording into %1").arg(QFileInfo(records_.path()).fileName())
                            : tr("Not recording: %1. The file was left untouched.").arg(records_.problem());
  if (!next.open && records_.path().isEmpty()) {
    next.database = tr("Not recording: no database file was chosen.");
  }
  if (const auto& patient = records_.patient(); patient && records_.session()) {
    const auto& session = *records_.session();
    next.patientSession =
        tr("Patient %1, session %2 of %3%4")
            .arg(patient->code)
            .arg(session.id)
            .arg(session.date.toString(Qt::ISODate))
            .arg(session.therapist.isEmpty() ? QString() : tr(", therapist %1").arg(session.therapist));
  } else {
    next.patientSession =
        next.open ? tr("No patient chosen: trials are recorded without a session.") : QString();
  }
  next.trial = liveTrialText();
  next.lastGoodAvailable = lastGood_;
  const bool changed = next.open != view_.open || next.database != view_.database ||
                       next.patientSession != view_.patientSession || next.trial != view_.trial ||
                       next.notice != view_.notice || next.failure != view_.failure ||
                       next.failureText != view_.failureText ||
                       next.lastGoodAvailable != view_.lastGoodAvailable;
  view_ = next;
  if (changed) {
    emit viewChanged();
  }
}

}  // namespace reachstim::gui
