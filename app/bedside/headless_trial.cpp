#include "app/bedside/headless_trial.h"

#include "app/bedside/trial_outcome.h"

#include "engine/kinematics/tracker_transform.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/runtime/virtual_clock_runner.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include <algorithm>
#include <cmath>

namespace reachstim::bedside {

namespace {

// Runs the ArmSystem tick and then lets the simulated world catch up by one period (hardware moves by
// itself: no clock to advance).
// A drill's faults are injected first, so the tick they are due in already reads the broken devices.
class Plant final : public TickHandler {
 public:
  Plant(ArmSystem& system, SimulationClock* clock, FaultSchedule& faults)
      : system_(system), clock_(clock), faults_(faults) {}
  void tick(const TickContext& context) noexcept override {
    faults_.apply(context.now_s);
    system_.tick(context);
    if (clock_) {
      clock_->advance(kSamplePeriod);
    }
  }

 private:
  ArmSystem& system_;
  SimulationClock* clock_;
  FaultSchedule& faults_;
};

// The virtual patient answers within the tick: every read is a new sample, every send is acknowledged at
// once and a brake told to lock has engaged by the next tick (30 ms). So under its clock a device that
// stops doing so is a fault at the next tick, where hardware keeps the allowances for its transport.
void oneTickAllowances(SafetyLimits& limits) {
  limits.sensor_stale_after_s = 0.5 * kSamplePeriod;
  limits.max_missed_acks = 0;
  limits.brake_response_s = kSamplePeriod;
}

}  // namespace

tasks::TaskContext taskContextFor(const ObjectLocator* objects, const SetupResult& setup,
                                  const tasks::TaskDefinition& task, std::uint64_t seed,
                                  const std::map<std::string, Eigen::Vector3d>& known) {
  tasks::TaskContext context;
  context.poses = {{"rest", setup.rest}, {"mouth", setup.mouth}};
  std::vector<std::string> names;
  for (const auto& step : task.steps) {
    if (step.kind != tasks::StepKind::Move || step.target.kind != tasks::TargetKind::Object) {
      continue;
    }
    if (const auto it = known.find(step.target.name); it != known.end()) {
      context.objects[it->first] = it->second;
    } else if (std::find(names.begin(), names.end(), step.target.name) == names.end()) {
      names.push_back(step.target.name);
    }
  }
  if (names.empty() || objects == nullptr) {
    return context;  // no objects, or nobody who sees them: the task machine refuses an unknown object
  }
  const std::vector<Eigen::Vector3d> seen = objects->locateObjects(names, seed);
  for (std::size_t i = 0; i < names.size(); ++i) {
    // The camera sees the marker in its own frame; the calibrated transform brings it to the global frame.
    context.objects[names[i]] = setup.kinematics.params.tracker.toGlobal(seen[i]);
  }
  return context;
}

ArmSystemSetup armSystemSetup(const SetupResult& setup, bool slipCorrection, motion::Controller controller) {
  ArmSystemSetup s;
  s.kinematics = setup.kinematics.params;
  s.mover.arm = setup.kinematics.params.arm;
  s.mover.stimulation = setup.stimulation;
  s.mover.shoulder = setup.shoulder.design;
  s.mover.config = motion::motionConfigFor(controller);
  s.mover.config.slip_correction = s.mover.config.slip_correction && slipCorrection;
  s.tracker_correction.enabled = controller == motion::Controller::ReachStim;  // the paper never did
  s.shoulder_model = setup.shoulder.fit.model;
  s.shoulder_baseline_rad = motion::predictionErrorRms(
      setup.shoulder.fit.model, s.fatigue.prediction_horizon_samples, setup.step_charges, setup.step_angles);
  const double degree = M_PI / 180.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s.safety.angle_min[j] = s.mover.limits.lower[static_cast<Eigen::Index>(j)] - 10 * degree;
    s.safety.angle_max[j] = s.mover.limits.upper[static_cast<Eigen::Index>(j)] + 10 * degree;
  }
  for (Muscle m : kAllMuscles) {
    s.safety.max_charge_uC[index(m)] = muscle(setup.stimulation, m).max_uC;
  }
  s.shoulder_intensity_uC = muscle(setup.stimulation, Muscle::DeltoidMedial).threshold_uC;
  // The first elbow activation ramps to this (ours; half of it with the paper's 2.5.5,
  // MotionConfig::elbow_ramp_fraction); with 0 the forearm would drop at the first release, so the middle of
  // the calibrated biceps range stands in for "the last activation".
  const auto& biceps = muscle(setup.stimulation, Muscle::Biceps);
  s.elbow_intensity_uC = 0.5 * (biceps.threshold_uC + biceps.max_uC);
  return s;
}

Result<trials::TrialRecord> runHeadlessTrial(const Backends& backends, const SetupResult& setup,
                                             const tasks::TaskDefinition& task,
                                             const HeadlessTrialOptions& options,
                                             std::array<double, 2>& intensities) {
  ArmSystemSetup systemSetup = armSystemSetup(setup, options.slip_correction, options.controller);
  systemSetup.recording = options.observer != nullptr;
  systemSetup.tracker_correction.enabled =
      systemSetup.tracker_correction.enabled && options.tracker_correction;
  // The paper's controller never learns (motion_config.h); ours does unless --no-learning.
  systemSetup.mover.config.learning =
      systemSetup.mover.config.learning && options.learning && options.learned != nullptr;
  if (options.learned) {
    systemSetup.learning = *options.learned;  // also names the task the fatigue baseline belongs to
  }
  if (options.fatigue_baseline) {
    systemSetup.fatigue_baseline = *options.fatigue_baseline;
  }
  if (intensities[0] > 0.0) {
    systemSetup.shoulder_intensity_uC = intensities[0];
    systemSetup.elbow_intensity_uC = intensities[1];
  }
  if (!backends.complete()) {
    return Error{"no stimulator, exoskeleton and tracker to run the trial on"};
  }
  const bool deviceFaults = std::any_of(options.faults.begin(), options.faults.end(),
                                        [](const FaultSpec& f) { return f.kind != FaultKind::EStop; });
  if (deviceFaults && backends.faults == nullptr) {
    return Error{"faults are drills for the virtual patient"};
  }
  if (backends.clock) {
    oneTickAllowances(systemSetup.safety);
  }
  EmergencyStop emergencyStop;
  FaultSchedule faults(options.faults, backends.faults, emergencyStop);
  auto system = std::make_unique<ArmSystem>(*backends.stimulator, *backends.exoskeleton, *backends.tracker,
                                            emergencyStop, systemSetup);
  auto loaded =
      system->load(task, taskContextFor(backends.objects, setup, task, options.seed, options.objects));
  if (!loaded) {
    return Error{"task '" + task.name + "': " + loaded.error()};
  }

  trials::TrialRecord record;
  record.subject = options.subject;
  record.trial = options.trial;
  record.task = task.name;
  Plant plant(*system, backends.clock, faults);
  if (options.observer) {
    if (auto ok = options.observer->started(*system, record); !ok) {
      return Error{ok.error()};
    }
  }

  tasks::Question asked = tasks::Question::None;
  double askedAt = 0.0;
  const auto drain = [&] {
    TelemetryRecord sample;
    while (system->telemetry().tryPop(sample)) {
      record.samples.push_back(sample);
    }
    Event event;
    while (system->events().tryPop(event)) {
      record.events.push_back(event);
    }
    MovementReport m;
    while (system->movements().tryPop(m)) {
      record.movements.push_back(toMovementResult(m, system->task().movementName(m.movement)));
    }
  };
  // The simulated user answers each question after the time a gaze selection or a hand action takes.
  const auto answer = [&](double now_s) {
    const tasks::Question q = system->question();
    if (q != asked) {
      asked = q;
      askedAt = now_s;
      return;
    }
    const double waited = now_s - askedAt;
    bool posted = false;
    switch (q) {
      case tasks::Question::Start:
        posted = waited >= options.answer_dwell_s && system->post(TaskCommand::Start);
        break;
      case tasks::Question::ConfirmCancel:
      case tasks::Question::GoStop:
        posted = waited >= options.answer_dwell_s && system->post(TaskCommand::AnswerGo);
        break;
      case tasks::Question::HandAction:
        posted = waited >= options.hand_action_s && system->post(TaskCommand::HandActionDone);
        break;
      case tasks::Question::None:
        break;
    }
    if (posted) {
      asked = tasks::Question::None;  // the next question, even of the same kind, is timed afresh
    }
  };
  bool started = false;
  double stoppedAt = -1.0;  // the tick time of the safe stop, < 0 while none
  // Ended by itself, or kRecordAfterStop_s after a safe stop (the supervised step keeps the safe state).
  const auto over = [&](double now_s) {
    started = started || system->taskState() != tasks::TaskState::Standby;
    if (stoppedAt < 0.0 && system->safetyLatched()) {
      stoppedAt = now_s;
    }
    if (stoppedAt >= 0.0) {
      return now_s >= stoppedAt + kRecordAfterStop_s - 1e-9;
    }
    return started && taskEnded(system->taskState());
  };
  // Hardware keeps its own time: without a clock to advance there is only the wall clock.
  if (options.realtime || options.commander || backends.clock == nullptr) {
    // 25 Hz on the wall clock through the real-time runner; this thread drains and answers meanwhile.
    RealtimeRunner runner;
    if (options.commander) {
      options.commander->attach(*system, emergencyStop, [&runner] { return runner.elapsedSeconds(); });
    }
    auto started = runner.start(plant);
    if (!started) {
      if (options.commander) {
        options.commander->detach();
      }
      return Error{"real-time runner: " + started.error()};
    }
    if (runner.schedulingWarning()[0] != '\0') {
      std::fprintf(stderr, "warning: %s\n", runner.schedulingWarning());
    }
    const auto t0 = std::chrono::steady_clock::now();
    double now = 0.0;
    while (!over(now) && now < options.max_trial_s) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      drain();
      answer(now);
    }
    runner.stop();
    if (options.commander) {
      for (const Event& e : options.commander->detach()) {
        record.events.push_back(e);
      }
    }
  } else {
    VirtualClockRunner runner;
    const auto maxTicks = static_cast<std::uint64_t>(options.max_trial_s / kSamplePeriod);
    runner.runUntil(
        plant,
        [&](const TickContext& context) {
          drain();
          answer(context.now_s);
          // The virtual clock outruns any disk: let the recorder catch up before its ring fills.
          while (options.observer &&
                 system->recordTelemetry().sizeApprox() > ArmSystem::kRecordCapacity / 2) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
          }
          return over(context.now_s);
        },
        maxTicks);
  }
  faults.clear();  // the drill is over; no tick runs now (this thread was the tick thread, or it stopped)
  drain();
  std::stable_sort(record.events.begin(), record.events.end(),
                   [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  record.outcome =
      taskEnded(system->taskState()) ? outcomeOf(system->taskState()) : trials::TrialOutcome::Aborted;
  intensities = {system->mover().storedShoulderIntensity(), system->mover().storedElbowIntensity()};
  if (options.learned) {
    *options.learned = system->mover().learning();
  }
  if (options.fatigue_baseline) {
    *options.fatigue_baseline = system->fatigueWatch().baseline();
  }
  if (options.observer) {
    if (auto ok = options.observer->finished(record); !ok) {
      return Error{ok.error()};
    }
  }
  return record;
}

}  // namespace reachstim::bedside
