#include "app/gui/trial_controller.h"

#include "app/bedside/files/calibration_json.h"
#include "app/bedside/trial_outcome.h"
#include "app/gui/task_texts.h"
#include "app/reports/trial_files.h"
#include "app/task_files/task_library.h"

#include <QDir>

#include <algorithm>
#include <chrono>

namespace reachstim::gui {

TrialController::TrialController(BedsideController& controller, QObject* parent)
    : QObject(parent), controller_(controller) {
  connect(&controller_, &BedsideController::drained, this, &TrialController::onDrained);
}

TrialController::~TrialController() {
  if (commander_ && running()) {
    commander_->detach();  // the activity may outlive this controller on the loop; the commander lets go now
  }
}

void TrialController::setSetup(const bedside::SetupResult& setup) {
  setup_ = setup;
  intensities_ = {0, 0};  // a new set-up starts from its own intensities
  learned_.clear();       // and learns afresh
  fatigueBaseline_ = {};
}

Result<bool> TrialController::loadCalibration(const QString& path) {
  auto read = bedside::readCalibrationFile(path);
  if (!read) {
    return Error{read.error()};
  }
  setSetup(*read);
  return true;
}

QStringList TrialController::taskNames() {
  return task_files::builtInTaskNames();
}

QString TrialController::taskTitle(const QString& name) {
  const auto task = task_files::loadTaskResource(name);
  return task ? taskTitleText(task->title) : name;
}

Result<bool> TrialController::run(const QString& taskName, bool simulatedUser, std::uint64_t seed) {
  if (!setup_) {
    return Error{"no set-up yet: run the set-up wizard or load a calibration.json"};
  }
  if (running()) {
    return Error{"a trial is running: abort it first"};
  }
  if (controller_.emergencyStopRaised()) {
    return Error{"the emergency stop is raised: the therapist resets it first"};
  }
  auto task = task_files::loadTaskResource(taskName);
  if (!task) {
    return Error{task.error()};
  }
  bedside::TrialActivityOptions options;
  options.seed = seed;
  options.simulated_user = simulatedUser;
  options.intensities = intensities_;
  options.learned = learned_;
  options.fatigue_baseline = fatigueBaseline_;
  options.recording = recording_;
  auto created = bedside::TrialActivity::create(controller_.backends(), controller_.emergencyStopFlag(),
                                                *setup_, *task, options);
  if (!created) {
    return Error{created.error()};
  }
  activity_ = std::shared_ptr<bedside::TrialActivity>(std::move(created.value()));
  movements_.clear();
  finished_ = false;
  if (commander_) {
    // The GUI's activity clock is the tick's, not readable from the commander's thread: wall time since
    // the start stamps its events (the same clock in real time; in fast mode the record says so).
    const auto started = std::chrono::steady_clock::now();
    commander_->attach(activity_->system(), controller_.emergencyStopFlag(), [started] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    });
  }
  controller_.start(activity_);
  emit trialStarted(taskName);
  return true;
}

void TrialController::setPaused(bool paused) {
  if (activity_) {
    activity_->setPaused(paused);
  }
}

bool TrialController::paused() const {
  return activity_ && activity_->paused();
}

void TrialController::abort() {
  if (running()) {
    activity_->post(Command{static_cast<std::uint16_t>(bedside::TaskCommand::Abort)});
  }
}

bool TrialController::answer(bedside::TaskCommand command) {
  if (!running() || paused()) {
    return false;  // while paused nothing is answered, by anyone
  }
  Command c;
  c.kind = static_cast<std::uint16_t>(command);
  return activity_->post(c);
}

bedside::TrialStatus TrialController::status() const {
  return activity_ && activity_->log().hasStatus ? activity_->log().status.trial : bedside::TrialStatus{};
}

QString TrialController::stateText() const {
  if (!activity_) {
    return tr("No trial yet.");
  }
  const bedside::TrialStatus s = status();
  QString text = taskStateText(s.task);
  if (s.movement >= 0) {
    text += tr(" — movement %1: %2")
                .arg(s.movement + 1)
                .arg(movementText(activity_->system().task().movementName(s.movement)));
  }
  if (s.paused) {
    text += tr(" (paused: holds at the next question)");
  }
  return text;
}

QString TrialController::askedText() const {
  if (!activity_) {
    return {};
  }
  const bedside::TrialStatus s = status();
  QString text = questionText(s.question);
  const auto& steps = activity_->task().steps;
  if ((s.question == tasks::Question::GoStop || s.question == tasks::Question::HandAction) && s.step >= 0 &&
      s.step < static_cast<int>(steps.size())) {
    text += ": " + taskTextKey(steps[static_cast<std::size_t>(s.step)].text_key);
  }
  return text;
}

void TrialController::onDrained() {
  if (!activity_) {
    return;
  }
  bedside::MovementReport reports[16];
  bool changed = false;
  for (std::size_t n; (n = activity_->drainMovements(reports, 16)) > 0;) {
    for (std::size_t i = 0; i < n; ++i) {
      const bedside::MovementReport& m = reports[i];
      movements_.push_back(bedside::toMovementResult(m, activity_->system().task().movementName(m.movement)));
      changed = true;
    }
  }
  if (changed) {
    emit movementsChanged();
  }
  emit statusChanged();

  const bedside::TrialStatus s = status();
  const auto& log = activity_->log();
  if (finished_ || s.finished_tick < 0 ||
      static_cast<std::int64_t>(log.telemetry.size()) <= s.finished_tick) {
    return;  // still running, or the last records are still on their way
  }
  finished_ = true;
  trials::TrialRecord record;
  record.subject = controller_.options().subject.toStdString();
  record.trial = static_cast<int>(trials_.size()) + 1;
  record.task = activity_->task().name;
  record.samples.assign(log.telemetry.begin(), log.telemetry.begin() + s.finished_tick + 1);
  const double end_s = record.samples.back().time_s;
  for (const Event& e : log.events) {
    if (e.time_s <= end_s + 1e-9) {
      record.events.push_back(e);
    }
  }
  commanderEvents_.clear();
  if (commander_) {
    commanderEvents_ = commander_->detach();
    record.events.insert(record.events.end(), commanderEvents_.begin(), commanderEvents_.end());
    std::stable_sort(record.events.begin(), record.events.end(),
                     [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  }
  record.movements = movements_;
  record.outcome = bedside::outcomeOf(s.task);
  intensities_ = s.intensities;
  learned_ = activity_->system().mover().learning();  // the trial has ended: no movement writes it now
  fatigueBaseline_ = activity_->system().fatigueWatch().baseline();
  trials_.push_back(record);
  emit trialFinished(trials_.back());
}

Result<QStringList> TrialController::exportTo(const QString& dir) const {
  if (trials_.empty()) {
    return Error{"no trial has ended yet"};
  }
  if (!QDir().mkpath(dir)) {
    return Error{"cannot create '" + dir.toStdString() + "'"};
  }
  const QDir out(dir);
  const QStringList files{out.filePath("movements.csv"), out.filePath("timeseries.csv"),
                          out.filePath("events.csv")};
  QString error;
  if (!reports::writeMovementsCsv(files[0], trials_, &error) ||
      !reports::writeTimeseriesCsv(files[1], trials_, &error) ||
      !reports::writeEventsCsv(files[2], trials_, &error)) {
    return Error{error.toStdString()};
  }
  return files;
}

}  // namespace reachstim::gui
