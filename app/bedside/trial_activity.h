#pragma once
// A task trial as a session activity: the ArmSystem tick (task machine -> mover -> supervisor -> devices)
// on the virtual patient, answered by the therapist's buttons, the gaze screen, or the simulated user.
// Timing matches the headless trial (app/bedside/headless_trial.cpp) exactly: ArmSystem tick, patient
// advance, then the user's answer, on a clock that starts at 0 with the activity. So with the same
// SetupResult, seed and a fresh patient, the GUI's fast mode reproduces the headless report.
//
// Pause (the therapist's "Pause"): the movement in progress finishes, then the trial holds at the next
// question with nothing stimulated and every brake locked; nothing is answered until Resume. Stopping a
// movement half-way would leave the task with no way to continue (the task machine aborts an interrupted
// movement), so an immediate stop is Abort, and the emergency stop is always there.
//
// Threads: as Activity. drainMovements() belongs to the GUI thread; system() may be read from any thread
// for the task's static information (names, steps) once created.

#include "app/bedside/activity.h"
#include "app/bedside/backends.h"
#include "app/bedside/setup_result.h"
#include "app/bedside/simulated_user.h"
#include "engine/common/result.h"
#include "engine/motion/fatigue_watch.h"
#include "engine/motion/movement_learning.h"
#include "engine/tasks/task_definition.h"

#include <memory>

namespace reachstim::bedside {

struct TrialActivityOptions {
  bool slip_correction = true;
  std::uint64_t seed = 1;                   // where the objects stand (taskContextFor)
  bool simulated_user = true;               // the virtual patient's user answers by itself
  std::array<double, 2> intensities{0, 0};  // stored intensities of the previous trial (0 = from set-up)
  bool recording = false;                   // also fill the recorder's rings (ArmSystemSetup::recording)
  // What earlier trials of the task taught the mover (engine/motion/movement_learning.h); after the trial
  // has ended, system().mover().learning() holds the updated table (the tick writes it only as a movement
  // ends).
  bool learning = true;
  motion::MovementLearning learned;
  motion::FatigueBaseline fatigue_baseline;  // likewise system().fatigueWatch().baseline() afterwards
};

class TrialActivity final : public Activity {
 public:
  // GUI thread; allocates. Builds the ArmSystem and loads the task with the objects placed for `seed`.
  // Asks the backend's object locator (outside the tick) where the task's objects stand.
  static Result<std::unique_ptr<TrialActivity>> create(const Backends& backends, EmergencyStop& emergencyStop,
                                                       const SetupResult& setup,
                                                       const tasks::TaskDefinition& task,
                                                       const TrialActivityOptions& options);

  void afterAdvance(const TickContext& local) noexcept override;
  std::size_t backlog() const noexcept override;
  std::size_t drainTelemetry(TelemetryRecord* out, std::size_t max) noexcept override;
  std::size_t drainEvents(Event* out, std::size_t max) noexcept override;
  std::uint64_t telemetryDropped() const noexcept override;
  // GUI thread. Task commands (TaskCommand codes) from the therapist's buttons or the gaze screen.
  bool post(const Command& command) override;
  bool requestReset() override;

  // GUI thread. Per-movement reports, oldest first.
  std::size_t drainMovements(MovementReport* out, std::size_t max) noexcept;
  // Any thread. See the header comment for what pausing means.
  void setPaused(bool paused) { paused_.store(paused, std::memory_order_release); }
  bool paused() const { return paused_.load(std::memory_order_acquire); }
  // Any thread; the task's static information.
  const ArmSystem& system() const { return *system_; }
  ArmSystem& system() { return *system_; }  // for a TrialCommander (trial_commander.h)
  const tasks::TaskDefinition& task() const { return task_; }
  const TrialActivityOptions& options() const { return options_; }
  // Any thread; real-time safe. The activity-clock time of the tick after which the task had ended (its
  // last record), -1 while it runs. Stored by that tick before it pushes any later record, so a consumer
  // that popped a later record sees it.
  double finishedTime_s() const { return finishedTime_s_.load(std::memory_order_acquire); }
  // Consumer side of the recorder's rings (filled with TrialActivityOptions::recording): the recorder
  // thread only, between Recorder::beginTrial() and finishTrial().
  SpscQueue<TelemetryRecord, ArmSystem::kRecordCapacity>& recordTelemetry() {
    return system_->recordTelemetry();
  }
  SpscQueue<Event, ArmSystem::kEventCapacity>& recordEvents() { return system_->recordEvents(); }
  // Any thread; real-time safe. Nobody drains the recorder's rings any more (the recording could not start,
  // its writes fail, or it ended): the fast runner stops waiting for them and a full ring counts its drops.
  void detachRecorder() { recorderAttached_.store(false, std::memory_order_release); }

 private:
  TrialActivity(std::unique_ptr<ArmSystem> system, const tasks::TaskDefinition& task,
                const TrialActivityOptions& options);
  void run(const TickContext& local) noexcept override;

  std::unique_ptr<ArmSystem> system_;
  tasks::TaskDefinition task_;
  TrialActivityOptions options_;
  SimulatedUser user_;
  std::atomic<bool> paused_{false};
  bool started_ = false;
  std::int64_t finishedTick_ = -1;
  std::atomic<double> finishedTime_s_{-1.0};
  std::atomic<bool> recorderAttached_{true};
};

}  // namespace reachstim::bedside
