#include "app/bedside/trial_activity.h"

#include <cstdio>

#include "app/bedside/trial_outcome.h"

#include "app/bedside/headless_trial.h"

#include <algorithm>

namespace reachstim::bedside {

Result<std::unique_ptr<TrialActivity>> TrialActivity::create(const Backends& backends,
                                                             EmergencyStop& emergencyStop,
                                                             const SetupResult& setup,
                                                             const tasks::TaskDefinition& task,
                                                             const TrialActivityOptions& options) {
  ArmSystemSetup systemSetup = armSystemSetup(setup, options.slip_correction);
  systemSetup.recording = options.recording;
  systemSetup.mover.config.learning = options.learning;
  systemSetup.learning = options.learned;
  systemSetup.fatigue_baseline = options.fatigue_baseline;
  if (options.intensities[0] > 0.0) {
    systemSetup.shoulder_intensity_uC = options.intensities[0];
    systemSetup.elbow_intensity_uC = options.intensities[1];
  }
  if (!backends.complete()) {
    return Error{"no stimulator, exoskeleton and tracker to run the trial on"};
  }
  auto system = std::make_unique<ArmSystem>(*backends.stimulator, *backends.exoskeleton, *backends.tracker,
                                            emergencyStop, systemSetup);
  auto loaded = system->load(task, taskContextFor(backends.objects, setup, task, options.seed));
  if (!loaded) {
    return Error{"task '" + task.name + "': " + loaded.error()};
  }
  return std::unique_ptr<TrialActivity>(new TrialActivity(std::move(system), task, options));
}

TrialActivity::TrialActivity(std::unique_ptr<ArmSystem> system, const tasks::TaskDefinition& task,
                             const TrialActivityOptions& options)
    : Activity(ActivityKind::Trial), system_(std::move(system)), task_(task), options_(options) {}

void TrialActivity::run(const TickContext& local) noexcept {
  system_->setPaused(paused_.load(std::memory_order_acquire));
  system_->tick(local);
}

void TrialActivity::afterAdvance(const TickContext& local) noexcept {
  const bool paused = paused_.load(std::memory_order_acquire);
  if (options_.simulated_user && finishedTick_ < 0) {
    user_.afterTick(*system_, local.now_s, paused);  // one run, as the headless trial: no START again
  }
  const tasks::TaskState state = system_->taskState();
  started_ = started_ || state != tasks::TaskState::Standby;
  if (started_ && taskEnded(state) && finishedTick_ < 0) {
    finishedTick_ = static_cast<std::int64_t>(local.index);
    finishedTime_s_.store(local.now_s, std::memory_order_release);
  }

  ActivityStatus status;
  status.time_s = local.now_s;
  status.latched = system_->safetyLatched();
  if (status.latched) {
    // The header's safe-state line names the cause, as for the set-up activities.
    std::snprintf(status.fault.data(), status.fault.size(), "%s", system_->faultReason());
  }
  TrialStatus& t = status.trial;
  t.task = state;
  t.question = system_->question();
  t.movement = system_->task().movementIndex();  // the tick thread owns the task machine
  t.step = system_->task().stepIndex();
  t.paused = paused;
  t.simulated_user = options_.simulated_user;
  t.finished_tick = finishedTick_;
  t.intensities = {system_->mover().storedShoulderIntensity(), system_->mover().storedElbowIntensity()};
  t.moving = system_->mover().busy();
  t.target_angles = system_->movementTargets();  // the task's target, also while the tracker corrects
  publish(status);
}

std::size_t TrialActivity::backlog() const noexcept {
  const std::size_t display = system_->telemetry().sizeApprox();
  if (!options_.recording || finishedTime_s() >= 0.0 || !recorderAttached_.load(std::memory_order_acquire)) {
    return display;  // nobody drains the recorder's ring (any more)
  }
  return std::max(display, system_->recordTelemetry().sizeApprox());  // the fast mode waits for the disk too
}

std::size_t TrialActivity::drainTelemetry(TelemetryRecord* out, std::size_t max) noexcept {
  return system_->telemetry().popBatch(out, max);
}

std::size_t TrialActivity::drainEvents(Event* out, std::size_t max) noexcept {
  return system_->events().popBatch(out, max);
}

std::uint64_t TrialActivity::telemetryDropped() const noexcept {
  return system_->telemetry().dropped();
}

std::size_t TrialActivity::drainMovements(MovementReport* out, std::size_t max) noexcept {
  return system_->movements().popBatch(out, max);
}

bool TrialActivity::post(const Command& command) {
  if (command.kind < kFirstTaskCommand) {
    return false;
  }
  return system_->post(static_cast<TaskCommand>(command.kind), command.argument,
                       Eigen::Vector3d(command.values[0], command.values[1], command.values[2]));
}

bool TrialActivity::requestReset() {
  // ArmSystem's mailbox carries the runtime's own TherapistReset next to the task commands.
  return system_->post(static_cast<TaskCommand>(CommandKind::TherapistReset));
}

}  // namespace reachstim::bedside
