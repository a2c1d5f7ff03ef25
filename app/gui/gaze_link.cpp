#include "app/gui/gaze_link.h"

#include "app/gui/task_texts.h"
#include "app/task_files/task_library.h"
#include "widgets/gaze/gaze_screen.h"

#include <QTimer>

#include <chrono>

namespace reachstim::gui {

namespace {
constexpr int kEmergency = 100;
constexpr int kIdle = 101;
}  // namespace

GazeLink::GazeLink(GazeScreen& screen, TrialController& trials, BedsideController& controller,
                   const settings::AppSettings& settings, GazeSource* source, QObject* parent)
    : QObject(parent), screen_(screen), trials_(trials), controller_(controller), source_(source) {
  if (source_) {
    // The tracker's samples carry steady-clock seconds (GazePoint); the pointer's must share that clock.
    screen_.setClock([] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    });
    auto* poll = new QTimer(this);
    poll->setInterval(GazeScreen::kPointerPollMs);
    connect(poll, &QTimer::timeout, this, &GazeLink::pollTracker);
    poll->start();
  }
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

void GazeLink::pollTracker() {
  const GazeSourceState state = source_->state();
  if (state != trackerState_) {
    const bool lost = trackerState_ == GazeSourceState::Tracking;
    trackerState_ = state;
    screen_.setPointerAsGaze(state != GazeSourceState::Tracking);
    if (state == GazeSourceState::Tracking) {
      emit message(tr("Eye tracker: tracking (%1).").arg(QString::fromStdString(source_->describe())));
    } else if (lost) {
      const bool pending = screen_.selection().pendingTarget() != nullptr;
      screen_.trackerLost();
      emit message(pending ? tr("Eye tracker lost: the selection was cancelled. The mouse is the gaze until "
                                "it is back.")
                           : tr("Eye tracker lost. The mouse is the gaze until it is back."));
    }
  }
  GazePoint points[64];
  const std::size_t n = source_->drain(points, 64);
  if (state != GazeSourceState::Tracking) {
    return;  // stale samples of a lost tracker say nothing about now
  }
  for (std::size_t i = 0; i < n; ++i) {
    screen_.feedGaze(points[i].time_s, QPointF(points[i].x, points[i].y), points[i].valid);
  }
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
