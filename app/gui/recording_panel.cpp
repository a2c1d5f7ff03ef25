#include "app/gui/recording_panel.h"

#include "app/gui/session_dialog.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::gui {

namespace {

QLabel* line(QWidget* parent, const char* name) {
  auto* label = new QLabel(parent);
  label->setObjectName(name);
  label->setWordWrap(true);
  return label;
}

}  // namespace

RecordingPanel::RecordingPanel(GuiRecording& recording, QWidget* parent)
    : QWidget(parent), recording_(recording) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  // One line each, elided: a long database path or patient entry must not widen the window.
  database_ = new ElidedLabel(Qt::ElideMiddle, this);
  database_->setObjectName("recordingDatabase");
  patient_ = new ElidedLabel(Qt::ElideRight, this);
  patient_->setObjectName("recordingPatient");
  session_ = new QPushButton(tr("Patient and session…"), this);
  session_->setObjectName("sessionButton");
  session_->setAutoDefault(false);
  row->addWidget(database_, 1);
  row->addWidget(patient_, 1);
  row->addWidget(session_);
  layout->addLayout(row);
  trial_ = line(this, "recordingTrial");
  notice_ = line(this, "recordingNotice");
  layout->addWidget(trial_);
  layout->addWidget(notice_);

  failure_ = new QFrame(this);
  failure_->setObjectName("recordingFailure");
  failure_->setFrameShape(QFrame::StyledPanel);
  failure_->setStyleSheet("QFrame#recordingFailure { background: #fff3cd; }");
  auto* failureRow = new QHBoxLayout(failure_);
  failureText_ = line(failure_, "recordingFailureText");
  stopAtEnd_ = new QPushButton(tr("Stop at the end of this movement"), failure_);
  stopAtEnd_->setObjectName("stopAtEndButton");
  stopAtEnd_->setDefault(true);  // the default answer
  stopNow_ = new QPushButton(tr("Stop now"), failure_);
  stopNow_->setObjectName("stopNowButton");
  stopNow_->setAutoDefault(false);
  failureRow->addWidget(failureText_, 1);
  failureRow->addWidget(stopAtEnd_);
  failureRow->addWidget(stopNow_);
  layout->addWidget(failure_);

  connect(session_, &QPushButton::clicked, this, &RecordingPanel::openSessionDialog);
  connect(stopAtEnd_, &QPushButton::clicked, &recording_, &GuiRecording::stopAtEndOfMovement);
  connect(stopNow_, &QPushButton::clicked, &recording_, &GuiRecording::stopNow);
  connect(&recording_, &GuiRecording::viewChanged, this, &RecordingPanel::showView);
  showView();
}

void RecordingPanel::openSessionDialog() {
  if (!dialog_) {
    dialog_ = new SessionDialog(window());
    connect(dialog_, &SessionDialog::sessionRequested, this, [this](const SessionForm& form) {
      auto started = recording_.startSession(form);
      if (!started) {
        dialog_->showError(
            tr("The session was not started: %1").arg(QString::fromStdString(started.error())));
        return;
      }
      dialog_->showError({});
      dialog_->accept();
    });
  }
  dialog_->show();
  dialog_->raise();
}

void RecordingPanel::showView() {
  const RecordingView& v = recording_.view();
  database_->setText(v.database);
  database_->setStyleSheet(v.open ? QString() : QString("color: #b00020; font-weight: bold;"));
  patient_->setText(v.patientSession);
  session_->setEnabled(v.open);
  trial_->setText(v.trial);
  trial_->setVisible(!v.trial.isEmpty());
  notice_->setText(v.notice);
  notice_->setVisible(!v.notice.isEmpty());
  failureText_->setText(v.failureText);
  failure_->setVisible(v.failure);
  if (v.failure && !stopAtEnd_->hasFocus()) {
    stopAtEnd_->setFocus();
  }
}

}  // namespace reachstim::gui
