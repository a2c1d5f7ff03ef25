#include "app/session/simulated_trial.h"

#include "engine/kinematics/tracker_transform.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/runtime/virtual_clock_runner.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include <cmath>
#include <random>

namespace reachstim::session {

namespace {

// Where the objects stand on the table in front of the user (global frame: shoulder origin, x forward,
// y inward, z up; the table top about 0.25 m below the shoulder). Each trial the object is put down
// again within +-2 cm.
struct TableObject {
  const char* name;
  Eigen::Vector3d position;
};
const TableObject kTable[] = {
    {"cup", {0.40, 0.06, -0.24}},          {"alarm_button", {0.38, 0.16, -0.26}},
    {"item", {0.40, -0.02, -0.24}},         // move_object: picked up here ...
    {"target_spot", {0.36, -0.10, -0.24}},  // ... and put down here
    {"body_spot", {0.34, 0.20, -0.27}},     // a marker on the lap, in front of the body
};

Eigen::Vector3d tablePosition(const std::string& name) {
  for (const auto& object : kTable) {
    if (name == object.name) {
      return object.position;
    }
  }
  return Eigen::Vector3d::Constant(std::nan(""));  // unknown object: the task machine refuses it
}

// Runs the ArmSystem tick and then lets the virtual patient's physics catch up by one period.
class SimulatedPlant final : public TickHandler {
 public:
  SimulatedPlant(ArmSystem& system, sim::VirtualPatient& patient) : system_(system), patient_(patient) {}
  void tick(const TickContext& context) noexcept override {
    system_.tick(context);
    patient_.advance(kSamplePeriod);
  }

 private:
  ArmSystem& system_;
  sim::VirtualPatient& patient_;
};

bool finished(tasks::TaskState state) {
  using S = tasks::TaskState;
  return state == S::Completed || state == S::Stopped || state == S::Aborted || state == S::EmergencyStopped;
}

TrialOutcome outcomeOf(tasks::TaskState state) {
  switch (state) {
    case tasks::TaskState::Completed:
      return TrialOutcome::Completed;
    case tasks::TaskState::EmergencyStopped:
      return TrialOutcome::EmergencyStop;
    default:
      return TrialOutcome::Aborted;
  }
}

}  // namespace

tasks::TaskContext taskContextFor(const sim::VirtualPatient& patient, const SetupResult& setup,
                                  const tasks::TaskDefinition& task, std::uint64_t seed) {
  tasks::TaskContext context;
  context.poses = {{"rest", setup.rest}, {"mouth", setup.mouth}};
  const auto& subject = patient.subject();
  TrackerTransform truth;
  truth.euler = subject.tracker_euler_rad;
  truth.t_k = subject.tracker_translation_m;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> placement(-0.02, 0.02);
  std::normal_distribution<double> cameraNoise(0.0, subject.sensors.tracker_noise_lateral_m);
  for (const auto& step : task.steps) {
    if (step.kind != tasks::StepKind::Move || step.target.kind != tasks::TargetKind::Object ||
        context.objects.count(step.target.name)) {
      continue;
    }
    Eigen::Vector3d where = tablePosition(step.target.name);
    where.x() += placement(rng);
    where.y() += placement(rng);
    // The camera sees the marker in its own frame; the calibrated transform brings it to the global frame.
    Eigen::Vector3d seen = truth.toTracker(where);
    for (int i = 0; i < 3; ++i) {
      seen[i] += cameraNoise(rng);
    }
    context.objects[step.target.name] = setup.kinematics.params.tracker.toGlobal(seen);
  }
  return context;
}

ArmSystemSetup armSystemSetup(const SetupResult& setup, bool slipCorrection) {
  ArmSystemSetup s;
  s.kinematics = setup.kinematics.params;
  s.mover.arm = setup.kinematics.params.arm;
  s.mover.stimulation = setup.stimulation;
  s.mover.shoulder = setup.shoulder.design;
  s.mover.config.slip_correction = slipCorrection;
  const double degree = M_PI / 180.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s.safety.angle_min[j] = s.mover.limits.lower[static_cast<Eigen::Index>(j)] - 10 * degree;
    s.safety.angle_max[j] = s.mover.limits.upper[static_cast<Eigen::Index>(j)] + 10 * degree;
  }
  for (Muscle m : kAllMuscles) {
    s.safety.max_charge_uC[index(m)] = muscle(setup.stimulation, m).max_uC;
  }
  s.shoulder_intensity_uC = muscle(setup.stimulation, Muscle::DeltoidMedial).threshold_uC;
  // The first elbow activation ramps to half of this (paper 2.5.5); with 0 the forearm would drop at the
  // first release, so the middle of the calibrated biceps range stands in for "the last activation".
  const auto& biceps = muscle(setup.stimulation, Muscle::Biceps);
  s.elbow_intensity_uC = 0.5 * (biceps.threshold_uC + biceps.max_uC);
  return s;
}

Result<TrialRecord> runSimulatedTrial(sim::VirtualPatient& patient, const SetupResult& setup,
                                      const tasks::TaskDefinition& task, const SimulatedTrialOptions& options,
                                      std::array<double, 2>& intensities) {
  ArmSystemSetup systemSetup = armSystemSetup(setup, options.slip_correction);
  systemSetup.recording = options.observer != nullptr;
  if (intensities[0] > 0.0) {
    systemSetup.shoulder_intensity_uC = intensities[0];
    systemSetup.elbow_intensity_uC = intensities[1];
  }
  EmergencyStop emergencyStop;
  auto system = std::make_unique<ArmSystem>(patient, patient, patient, emergencyStop, systemSetup);
  auto loaded = system->load(task, taskContextFor(patient, setup, task, options.seed));
  if (!loaded) {
    return Error{"task '" + task.name + "': " + loaded.error()};
  }

  TrialRecord record;
  record.subject = options.subject;
  record.trial = options.trial;
  record.task = task.name;
  SimulatedPlant plant(*system, patient);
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
  const auto over = [&] {
    started = started || system->taskState() != tasks::TaskState::Standby;
    return started && finished(system->taskState());
  };
  if (options.realtime) {
    // 25 Hz on the wall clock through the real-time runner; this thread drains and answers meanwhile.
    RealtimeRunner runner;
    if (auto ok = runner.start(plant); !ok) {
      return Error{"real-time runner: " + ok.error()};
    }
    if (runner.schedulingWarning()[0] != '\0') {
      std::fprintf(stderr, "warning: %s\n", runner.schedulingWarning());
    }
    const auto t0 = std::chrono::steady_clock::now();
    double now = 0.0;
    while (!over() && now < options.max_trial_s) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      drain();
      answer(now);
    }
    runner.stop();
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
          return over();
        },
        maxTicks);
  }
  drain();
  record.outcome = finished(system->taskState()) ? outcomeOf(system->taskState()) : TrialOutcome::Aborted;
  intensities = {system->mover().storedShoulderIntensity(), system->mover().storedElbowIntensity()};
  if (options.observer) {
    if (auto ok = options.observer->finished(record); !ok) {
      return Error{ok.error()};
    }
  }
  return record;
}

}  // namespace reachstim::session
