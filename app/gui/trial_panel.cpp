#include "app/gui/trial_panel.h"

#include "widgets/indicators/screen_number.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace reachstim::gui {

TrialPanel::TrialPanel(TrialController& trials, std::uint64_t seed, QWidget* parent)
    : QWidget(parent), trials_(trials), seed_(seed) {
  setObjectName("trialPanel");
  auto* layout = new QVBoxLayout(this);
  setup_ = new QLabel(this);
  setup_->setObjectName("setupLabel");
  setup_->setWordWrap(true);
  layout->addWidget(setup_);

  auto* choose = new QGroupBox(tr("Task"), this);
  auto* form = new QFormLayout(choose);
  task_ = new QComboBox(choose);
  task_->setObjectName("taskCombo");
  for (const QString& name : TrialController::taskNames()) {
    task_->addItem(TrialController::taskTitle(name), name);  // the title shown, the name kept
  }
  selectTask("drinking");
  simulatedUser_ = new QCheckBox(tr("The virtual patient's user answers by itself"), choose);
  simulatedUser_->setObjectName("simulatedUserBox");
  simulatedUser_->setChecked(true);
  form->addRow(tr("Task:"), task_);
  form->addRow(simulatedUser_);
  layout->addWidget(choose);

  auto* control = new QGridLayout;
  run_ = new QPushButton(tr("Run"), this);
  run_->setObjectName("runButton");
  pause_ = new QPushButton(tr("Pause"), this);
  pause_->setObjectName("pauseButton");
  pause_->setCheckable(true);
  pause_->setToolTip(
      tr("Finishes the movement in progress, then holds at the next question with stimulation "
         "off and all brakes locked. Abort stops at once."));
  abort_ = new QPushButton(tr("Abort"), this);
  abort_->setObjectName("abortButton");
  abort_->setToolTip(tr("Stops the task at once: stimulation off, all brakes locked."));
  control->addWidget(run_, 0, 0);
  control->addWidget(pause_, 0, 1);
  control->addWidget(abort_, 0, 2);
  layout->addLayout(control);
  pauseNote_ =
      new QLabel(tr("Pause holds at the next question (the running movement ends first); Abort stops at "
                    "once."),
                 this);
  pauseNote_->setWordWrap(true);
  layout->addWidget(pauseNote_);

  auto* now = new QGroupBox(tr("Now"), this);
  auto* nowForm = new QFormLayout(now);
  state_ = new QLabel(now);
  state_->setObjectName("trialState");
  state_->setWordWrap(true);
  asked_ = new QLabel(now);
  asked_->setObjectName("trialAsked");
  asked_->setWordWrap(true);
  nowForm->addRow(tr("Step:"), state_);
  nowForm->addRow(tr("The user is asked to:"), asked_);
  layout->addWidget(now);

  auto* answers = new QGroupBox(tr("Answer for the user"), this);
  auto* grid = new QGridLayout(answers);
  startAnswer_ = new QPushButton(tr("START"), answers);
  startAnswer_->setObjectName("answerStart");
  go_ = new QPushButton(tr("GO / confirm"), answers);
  go_->setObjectName("answerGo");
  stop_ = new QPushButton(tr("STOP / cancel"), answers);
  stop_->setObjectName("answerStop");
  hand_ = new QPushButton(tr("Hand action done"), answers);
  hand_->setObjectName("answerHand");
  grid->addWidget(startAnswer_, 0, 0);
  grid->addWidget(go_, 0, 1);
  grid->addWidget(stop_, 0, 2);
  grid->addWidget(hand_, 1, 0, 1, 3);
  layout->addWidget(answers);
  gaze_ = new QPushButton(tr("Open the gaze screen"), this);
  gaze_->setObjectName("gazeButton");
  layout->addWidget(gaze_);
  layout->addStretch();
  for (QPushButton* b : {run_, pause_, abort_, startAnswer_, go_, stop_, hand_, gaze_}) {
    b->setAutoDefault(false);
  }

  connect(run_, &QPushButton::clicked, this, &TrialPanel::onRun);
  connect(pause_, &QPushButton::toggled, this, [this](bool on) {
    trials_.setPaused(on);
    emit message(on ? tr("Paused: the trial holds at the next question.") : tr("Resumed."));
    refresh();
  });
  connect(abort_, &QPushButton::clicked, this, [this] {
    trials_.abort();
    emit message(tr("Trial aborted: stimulation off, brakes locked."));
  });
  using bedside::TaskCommand;
  connect(startAnswer_, &QPushButton::clicked, this, [this] { trials_.answer(TaskCommand::Start); });
  connect(go_, &QPushButton::clicked, this, [this] { trials_.answer(TaskCommand::AnswerGo); });
  connect(stop_, &QPushButton::clicked, this, [this] { trials_.answer(TaskCommand::AnswerStop); });
  connect(hand_, &QPushButton::clicked, this, [this] { trials_.answer(TaskCommand::HandActionDone); });
  connect(gaze_, &QPushButton::clicked, this, &TrialPanel::gazeScreenRequested);
  connect(&trials_, &TrialController::statusChanged, this, &TrialPanel::refresh);
  refresh();
}

void TrialPanel::onRun() {
  if (pause_->isChecked()) {
    pause_->setChecked(false);
  }
  auto started = trials_.run(task_->currentData().toString(), simulatedUser_->isChecked(), seed_);
  emit message(started ? tr("Trial started: %1.").arg(task_->currentText())
                       : tr("Not started: %1").arg(QString::fromStdString(started.error())));
  refresh();
}

void TrialPanel::runFromGaze(const QString& task) {
  if (trials_.running()) {
    return;
  }
  if (!selectTask(task)) {
    emit message(tr("Not started: no task %1.").arg(task));
    return;
  }
  simulatedUser_->setChecked(false);
  onRun();
}

bool TrialPanel::selectTask(const QString& name) {
  const int index = task_->findData(name);
  if (index >= 0) {
    task_->setCurrentIndex(index);
  }
  return index >= 0;
}

void TrialPanel::refresh() {
  const bool running = trials_.running();
  setup_->setText(trials_.hasSetup()
                      ? tr("Set-up ready (calibration RMS %1 cm, shoulder fit %2 %).")
                            .arg(screenNumber(trials_.setup().kinematics.rms_m * 100, 2))
                            .arg(screenNumber(trials_.setup().shoulder.fit.fit_percent, 1))
                      : tr("No set-up yet: run the set-up wizard or load a calibration.json."));
  run_->setEnabled(trials_.canRun());
  task_->setEnabled(!running);
  simulatedUser_->setEnabled(!running);
  pause_->setEnabled(running);
  abort_->setEnabled(running);
  state_->setText(trials_.stateText());
  asked_->setText(running ? trials_.askedText() : QString());
  const bedside::TrialStatus s = trials_.status();
  const bool manual = running && !s.simulated_user && !s.paused;
  using Q = tasks::Question;
  startAnswer_->setEnabled(manual && s.question == Q::Start);
  go_->setEnabled(manual && (s.question == Q::ConfirmCancel || s.question == Q::GoStop));
  stop_->setEnabled(manual && (s.question == Q::ConfirmCancel || s.question == Q::GoStop));
  hand_->setEnabled(manual && s.question == Q::HandAction);
}

}  // namespace reachstim::gui
