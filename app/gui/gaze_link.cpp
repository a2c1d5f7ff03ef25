#include "app/gui/gaze_link.h"

#include "app/gui/task_texts.h"
#include "app/task_files/task_library.h"
#include "widgets/gaze/gaze_screen.h"

namespace reachstim::gui {

namespace {
constexpr int kEmergency = 100;
constexpr int kIdle = 101;
}  // namespace

GazeLink::GazeLink(GazeScreen& screen, TrialController& trials, BedsideController& controller,
                   const settings::AppSettings& settings, QObject* parent)
    : QObject(parent), screen_(screen), trials_(trials), controller_(controller) {
  gaze::SelectionSettings selection;
  selection.dwell_s = settings.gazeDwellSeconds();
  selection.dispersion = settings.gazeDispersion();
  screen_.setSettings(selection);
  using bedside::TaskCommand;
  connect(&screen_, &GazeScreen::startRequested, this, &GazeLink::onStart);
  connect(&screen_, &GazeScreen::targetChosen, this, &GazeLink::onTargetChosen);
  connect(&screen_, &GazeScreen::answered, this, [this](bool go) {
    const tasks::Question q = trials_.status().question;
    if (q == tasks::Question::HandAction) {
      trials_.answer(TaskCommand::HandActionDone);  // GO = "done"
    } else {
      trials_.answer(go ? TaskCommand::AnswerGo : TaskCommand::AnswerStop);
    }
  });
  connect(&trials_, &TrialController::statusChanged, this, &GazeLink::sync);
  sync();
}

void GazeLink::onStart() {
  if (!trials_.running()) {
    return;  // the screen now shows the workspace: the choice there says which task
  }
  // The screen's own confirm step is the task's ConfirmCancel answer.
  trials_.answer(bedside::TaskCommand::Start);
  trials_.answer(bedside::TaskCommand::AnswerGo);
}

void GazeLink::onTargetChosen(const QString& id) {
  const QString task = trials_.running() ? QString() : task_files::taskForGazeTarget(id);
  if (task.isEmpty()) {
    emit message(tr("Gaze choice '%1' starts no task.").arg(id));
    shown_ = -1;
    sync();
    return;
  }
  startedByGaze_ = true;
  emit taskRequested(task);
  if (!trials_.running()) {
    startedByGaze_ = false;  // not started (no set-up yet, ...): the owner said why
    shown_ = -1;
  }
  sync();
}

void GazeLink::sync() {
  if (startedByGaze_ && trials_.running() && trials_.status().question == tasks::Question::Start) {
    startedByGaze_ = false;  // the user already selected START and confirmed the object
    onStart();
  }
  if (!trials_.running()) {
    startedByGaze_ = false;
  }
  int want = kIdle;
  if (controller_.emergencyStopRaised() || trials_.status().task == tasks::TaskState::EmergencyStopped) {
    want = kEmergency;
  } else if (trials_.running() && !trials_.status().simulated_user) {
    want = static_cast<int>(trials_.status().question);
  }
  if (want == shown_) {
    return;
  }
  shown_ = want;
  switch (want) {
    case kEmergency:
      screen_.showEmergencyStopped();
      break;
    case static_cast<int>(tasks::Question::Start):
    case kIdle:
      screen_.showStandby();
      break;
    case static_cast<int>(tasks::Question::GoStop):
    case static_cast<int>(tasks::Question::HandAction):
      screen_.askGoStop(trials_.askedText());
      break;
    default:
      screen_.showBusy(tr("Please wait: the arm is moving."));
      break;
  }
}

}  // namespace reachstim::gui
