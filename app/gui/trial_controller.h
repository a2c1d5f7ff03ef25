#pragma once
// The task trials of a session: runs one on the session loop (TrialActivity), forwards the therapist's
// trial controls, collects the per-movement reports and, when the run has ended, the trial record in
// exactly the shape the headless trial produces (samples up to and including the tick after which the
// task had ended, the events until then, one result per movement), and exports the report files
// (app/reports/trial_files.h).
//
// Threading: GUI thread only, every method and signal.

#include "app/bedside/setup_result.h"
#include "app/bedside/trial_activity.h"
#include "app/bedside/trial_commander.h"
#include "app/gui/bedside_controller.h"
#include "engine/trials/trial_record.h"

#include <QObject>
#include <QStringList>

#include <optional>
#include <vector>

namespace reachstim::gui {

class TrialController : public QObject {
  Q_OBJECT
 public:
  // GUI thread. The controller must outlive the session.
  explicit TrialController(BedsideController& controller, QObject* parent = nullptr);
  ~TrialController() override;

  // GUI thread. The set-up the trials use (from the wizard or a calibration.json).
  void setSetup(const bedside::SetupResult& setup);
  Result<bool> loadCalibration(const QString& path);
  bool hasSetup() const { return setup_.has_value(); }
  // GUI thread. A new trial may start: a set-up exists, none runs, the emergency stop is not raised.
  bool canRun() const { return hasSetup() && !running() && !controller_.emergencyStopRaised(); }
  const bedside::SetupResult& setup() const { return *setup_; }
  // GUI thread. Whether the next trials also fill the recorder's rings (GuiRecording turns it on when the
  // database is open); the recording itself is GuiRecording's.
  void setRecording(bool on) { recording_ = on; }
  // GUI thread. Commands from outside (the module link) for every trial from the next on; null for
  // none. It must outlive this controller; its events join each trial's record.
  void setCommander(bedside::TrialCommander* commander) { commander_ = commander; }
  bool recording() const { return recording_; }

  // GUI thread. The shipped tasks (their file names: the key a trial is started and recorded by).
  static QStringList taskNames();
  // GUI thread. What the task list shows for one of them: its title, translated ("Aus einer Tasse
  // trinken"); the name itself when the task cannot be read.
  static QString taskTitle(const QString& name);
  // GUI thread. Starts `task` now; `seed` places the objects (taskContextFor). Refused without a set-up
  // or while a trial runs.
  Result<bool> run(const QString& task, bool simulatedUser, std::uint64_t seed);
  // GUI thread. See TrialActivity for what pausing means.
  void setPaused(bool paused);
  bool paused() const;
  // GUI thread. Aborts the task at once: the mover stops, charge 0, brakes locked.
  void abort();
  // GUI thread. The therapist answers in the user's place (or the gaze screen does).
  bool answer(bedside::TaskCommand command);

  // GUI thread. The trial running or last run (null before the first).
  const std::shared_ptr<bedside::TrialActivity>& activity() const { return activity_; }
  bool running() const { return activity_ && !finished_; }
  // GUI thread. Its newest status (default before it ticked).
  bedside::TrialStatus status() const;
  // GUI thread. What the task machine is doing and asking, in words.
  QString stateText() const;
  QString askedText() const;
  // GUI thread. The movements reported so far by the current trial.
  const std::vector<trials::MovementResult>& movements() const { return movements_; }
  // GUI thread. The events the commander (the module link) recorded in the last ended trial: in its record
  // with the tick's own, but never through the tick's queue, so the recording adds them (GuiRecording).
  const std::vector<Event>& lastCommanderEvents() const { return commanderEvents_; }
  // GUI thread. Every trial of this session that has ended, oldest first.
  const std::vector<trials::TrialRecord>& trials() const { return trials_; }
  // GUI thread. movements.csv, timeseries.csv and events.csv of every ended trial into `dir`.
  Result<QStringList> exportTo(const QString& dir) const;

 signals:
  void trialStarted(const QString& task);
  void movementsChanged();
  void statusChanged();
  void trialFinished(const trials::TrialRecord& record);

 private:
  void onDrained();

  BedsideController& controller_;
  std::optional<bedside::SetupResult> setup_;
  std::shared_ptr<bedside::TrialActivity> activity_;
  std::vector<trials::MovementResult> movements_;
  std::vector<trials::TrialRecord> trials_;
  bool finished_ = false;
  bool recording_ = false;
  bedside::TrialCommander* commander_ = nullptr;
  std::vector<Event> commanderEvents_;
  std::array<double, 2> intensities_{0, 0};
  motion::MovementLearning learned_;  // carried from trial to trial of one set-up
  motion::FatigueBaseline fatigueBaseline_;
};

}  // namespace reachstim::gui
