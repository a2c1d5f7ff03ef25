#include "tools/arm_drop/arm_drop_probe.h"

#include "app/backends/simulated_backends.h"
#include "app/bedside/headless_trial.h"
#include "app/bedside/simulated_setup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace reachstim::armdrop {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// The patient's clock as the bedside advances it, with the stop armed at its moment and the joints watched
// for kWatch_s after it.
class StopClock final : public SimulationClock {
 public:
  StopClock(sim::VirtualPatient& patient, double stop_s, double trace_before_s)
      : patient_(patient),
        stop_s_(stop_s),
        trace_from_s_(trace_before_s > 0.0 ? stop_s - trace_before_s : kNever) {}

  void advance(double dt_s) override {
    patient_.advance(dt_s);
    const double now = patient_.time();
    if (now >= trace_from_s_ - 1e-9 && (!out_.stopped || now <= out_.stop_s + kWatch_s + 1e-9)) {
      record(now);
    }
    if (!out_.stopped && now >= stop_s_ - 1e-9) {
      // Read by the next tick, which latches and writes the safe command at this moment.
      sim::FaultInjection faults = patient_.faults();
      faults.nan_angle[index(Joint::Elbow)] = true;
      patient_.setFaults(faults);
      out_.stopped = true;
      out_.stop_s = now;
      out_.angle_at_stop = patient_.trueAngles();
    } else if (out_.stopped && now <= out_.stop_s + kWatch_s + 1e-9) {
      const JointArray q = patient_.trueAngles();
      for (std::size_t j = 0; j < kJointCount; ++j) {
        out_.moved_rad[j] = std::max(out_.moved_rad[j], std::abs(q[j] - out_.angle_at_stop[j]));
      }
    }
  }
  double time() const override { return patient_.time(); }

  bool watching() const { return out_.stopped && patient_.time() < out_.stop_s + kWatch_s - 1e-9; }
  StopOutcome& outcome() { return out_; }

 private:
  void record(double now) {
    TraceRow row;
    row.t_s = now;
    row.angle_rad = patient_.trueAngles();
    row.velocity_rad_s = patient_.trueVelocities();
    row.biceps_uC = patient_.appliedCharge()[index(Muscle::Biceps)];
    row.biceps_torque_Nm = patient_.muscleTorque(Muscle::Biceps);
    row.elbow_brake_Nm = patient_.brakeTorque(Joint::Elbow);
    row.elbow_brake_fraction = patient_.brakeHoldingFraction(Joint::Elbow);
    row.elbow_stuck = patient_.jointStuck(Joint::Elbow);
    out_.trace.push_back(row);
  }

  sim::VirtualPatient& patient_;
  double stop_s_;
  double trace_from_s_;
  StopOutcome out_;
};

struct Run {
  std::vector<PhaseSpan> phases;
  StopOutcome outcome;
};

void closeLast(std::vector<PhaseSpan>& phases, double end_s) {
  if (!phases.empty()) {
    phases.back().end_s = end_s;
  }
}

Result<Run> run(const std::string& subjectName, const tasks::TaskDefinition& task, double stop_s,
                double trace_before_s) {
  auto subject = sim::subjectPreset(subjectName);
  if (!subject) {
    return Error{subject.error()};
  }
  auto created = sim::VirtualPatient::create(*subject);
  if (!created) {
    return Error{created.error()};
  }
  sim::VirtualPatient& patient = **created;
  StopClock clock(patient, stop_s, trace_before_s);
  bedside::Backends backends = backends::simulatedBackends(patient);
  backends.clock = &clock;

  Run result;
  bedside::SimulatedSetupOptions options;
  options.phase_started = [&](const std::string& phase, double) {
    closeLast(result.phases, patient.time());
    result.phases.push_back({phase, patient.time(), patient.time()});
  };
  auto setup = bedside::runSimulatedSetup(backends, options);
  closeLast(result.phases, patient.time());
  if (!setup) {
    result.outcome.ended = "set-up: " + setup.error();
  } else {
    bedside::HeadlessTrialOptions trialOptions;
    trialOptions.subject = subjectName;
    std::array<double, 2> intensities{0.0, 0.0};
    const double trialStart = patient.time();
    auto trial = bedside::runHeadlessTrial(backends, *setup, task, trialOptions, intensities);
    if (!trial) {
      return Error{"trial: " + trial.error()};
    }
    result.outcome.ended = "trial: " + std::string(trials::name(trial->outcome));
    double last = trialStart;
    int ordinal = 0;
    for (const trials::MovementResult& m : trial->movements) {
      ++ordinal;
      if (trialStart + m.start_s > last) {
        result.phases.push_back({"trial (between movements)", last, trialStart + m.start_s});
      }
      result.phases.push_back(
          {"trial " + std::to_string(ordinal) + " " + m.name, trialStart + m.start_s, trialStart + m.end_s});
      last = trialStart + m.end_s;
    }
    if (patient.time() > last) {
      result.phases.push_back({"trial (between movements)", last, patient.time()});
    }
  }
  // Whatever ended the run, the supervisor would keep writing the safe command: so does the probe.
  while (clock.watching()) {
    patient.stopAll();
    patient.setBrakes({true, true, true});
    clock.advance(kSamplePeriod);
  }
  result.outcome.stopped = clock.outcome().stopped;
  result.outcome.stop_s = clock.outcome().stop_s;
  result.outcome.moved_rad = clock.outcome().moved_rad;
  result.outcome.angle_at_stop = clock.outcome().angle_at_stop;
  result.outcome.trace = std::move(clock.outcome().trace);
  return result;
}

}  // namespace

Result<std::vector<PhaseSpan>> referencePhases(const std::string& subject,
                                               const tasks::TaskDefinition& task) {
  auto reference = run(subject, task, kNever, 0.0);
  if (!reference) {
    return Error{reference.error()};
  }
  if (reference->outcome.ended.rfind("set-up", 0) == 0) {
    return Error{subject + " " + reference->outcome.ended};
  }
  return reference->phases;
}

Result<StopOutcome> stopAt(const std::string& subject, const tasks::TaskDefinition& task, double stop_s,
                           double trace_before_s) {
  auto stopped = run(subject, task, stop_s, trace_before_s);
  if (!stopped) {
    return Error{stopped.error()};
  }
  return stopped->outcome;
}

std::string phaseAt(const std::vector<PhaseSpan>& phases, double t_s) {
  for (const PhaseSpan& p : phases) {
    if (t_s >= p.start_s && t_s < p.end_s) {
      return p.name;
    }
  }
  return {};
}

}  // namespace reachstim::armdrop
