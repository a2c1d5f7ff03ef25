// Real-time factor of the virtual patient: a 70 s drinking-task-length trial (paper Table 4: 71.4 s
// mean) of 25 Hz ticks with a simple sequential stimulation pattern (one joint moves while the
// other two are braked, as in the paper's sequential control), repeated for every subject S1-S5 and
// for several physics steps. Prints the cost per 40 ms tick and simulated time / wall time.
// Then the same with the engine in the loop: the shoulder identified from a simulated step (paper
// 2.5.2), the RST controller designed, and the engine's SequentialMover driving the patient through
// rest -> cup -> mouth -> cup -> rest for 70 s of ticks.
//
//   cmake --build build --target bench_virtual_patient && ./build/bin/bench_virtual_patient
#include "devices/sim/virtual_patient.h"
#include "engine/control/pole_placement.h"
#include "engine/identification/arx_identification.h"
#include "engine/motion/sequential_mover.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace reachstim;
using namespace reachstim::sim;

namespace {

constexpr double kTrialSeconds = 70.0;
constexpr int kTicks = static_cast<int>(kTrialSeconds / kSamplePeriod);

// Eight ~9 s phases: shoulder up (medial deltoid), rotate in (anterior), flex elbow (biceps), hold,
// and back; charges ramp between the subject's threshold and comfort limit.
void patternTick(int tick, const SubjectParams& s, MuscleArray& charge, BrakeArray& brakes) {
  const int phase = (tick / 220) % 8;
  const double ramp = 0.5 - 0.5 * std::cos(3.14159265358979 * (tick % 220) / 220.0);
  const auto level = [&](Muscle m, double x) {
    const double lo = s.motion_threshold_uC[index(m)], hi = s.max_tolerated_uC[index(m)];
    return lo + x * (hi - lo);
  };
  charge = {};
  brakes = {true, true, true};
  switch (phase) {
    case 0:
    case 4:
      charge[index(Muscle::DeltoidMedial)] = level(Muscle::DeltoidMedial, 0.2 + 0.5 * ramp);
      brakes[index(Joint::ShoulderElevation)] = false;
      break;
    case 1:
    case 5:
      charge[index(Muscle::DeltoidAnterior)] = level(Muscle::DeltoidAnterior, 0.6 * ramp);
      brakes[index(Joint::ShoulderRotation)] = false;
      break;
    case 2:
    case 6:
      charge[index(Muscle::Biceps)] = level(Muscle::Biceps, 0.3 + 0.4 * ramp);
      brakes[index(Joint::Elbow)] = false;
      break;
    default:  // everything locked, no stimulation
      break;
  }
}

struct Measurement {
  double wall_s = 0.0;
  double sim_s = 0.0;
  double worst_tick_us = 0.0;
};

Measurement runTrial(const SubjectParams& s, double step_s) {
  VirtualPatientOptions options;
  options.step_s = step_s;
  auto created = VirtualPatient::create(s, options);
  if (!created.ok()) {
    std::fprintf(stderr, "%s\n", created.error().c_str());
    return {};
  }
  auto vp = std::move(created.value());
  MuscleArray charge{};
  BrakeArray brakes{};
  Measurement m;
  double checksum = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kTicks; ++k) {
    const auto tick_start = std::chrono::steady_clock::now();
    const ExoskeletonReading r = vp->read();
    const TrackerSample t = vp->latest();
    checksum += r.angles[0] + t.hand_k.x();
    patternTick(k, s, charge, brakes);
    vp->send(charge);
    vp->setBrakes(brakes);
    vp->advance(kSamplePeriod);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - tick_start).count();
    m.worst_tick_us = std::max(m.worst_tick_us, us);
  }
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.sim_s = vp->time();
  if (!std::isfinite(checksum)) {
    std::printf("(non-finite state)\n");
  }
  return m;
}

// The paper's step response on the patient, identified and turned into the shoulder controller.
Result<control::RstDesign> shoulderDesign(VirtualPatient& vp) {
  const SubjectParams& s = vp.subject();
  const std::size_t dm = index(Muscle::DeltoidMedial);
  const double low = s.motion_threshold_uC[dm] + 0.2 * (s.max_tolerated_uC[dm] - s.motion_threshold_uC[dm]);
  const double high = s.motion_threshold_uC[dm] + 0.8 * (s.max_tolerated_uC[dm] - s.motion_threshold_uC[dm]);
  MuscleArray charge{};
  charge[dm] = low;
  vp.setBrakes({false, true, true});
  for (int k = 0; k < 150; ++k) {
    vp.send(charge);
    vp.advance(kSamplePeriod);
  }
  std::vector<double> u, y;
  for (int k = 0; k < 150; ++k) {
    charge[dm] = k < 25 ? low : high;
    y.push_back(vp.read().angles[index(Joint::ShoulderElevation)]);
    u.push_back(charge[dm]);
    vp.send(charge);
    vp.advance(kSamplePeriod);
  }
  vp.stopAll();
  vp.setBrakes({true, true, true});
  auto fit = identification::identifyArxIv(u, y);
  if (!fit.ok()) {
    return Error{fit.error()};
  }
  return control::designPolePlacement(fit->model);
}

struct LoopMeasurement {
  Measurement timing;
  int movements_done = 0;
  int reached = 0;
};

LoopMeasurement runClosedLoop(const SubjectParams& s) {
  LoopMeasurement out;
  auto vp = std::move(VirtualPatient::create(s).value());
  auto design = shoulderDesign(*vp);
  if (!design.ok()) {
    std::fprintf(stderr, "%s: %s\n", s.name.c_str(), design.error().c_str());
    return out;
  }
  motion::MoverSetup setup;
  setup.arm = {s.upper_arm_length_m, s.forearm_length_m, s.humeral_rotation_rad};
  for (Muscle m : kAllMuscles) {
    setup.stimulation[index(m)] = {s.motion_threshold_uC[index(m)], s.max_tolerated_uC[index(m)]};
  }
  setup.shoulder = *design;
  motion::SequentialMover mover;
  mover.configure(setup);
  const std::array<JointArray, 5> poses{
      {{0.26, 0.0, 1.2}, {0.70, 0.35, 0.9}, {0.61, 0.87, 2.2}, {0.70, 0.35, 0.9}, {0.26, 0.0, 1.2}}};
  vp->guideTo(poses[0], 0.6);
  for (int k = 0; k < 200 && !vp->guideSettled(); ++k) {
    vp->advance(kSamplePeriod);
  }
  vp->releaseGuide();
  const auto angles = [&vp] { return vp->read().angles; };
  mover.setStoredReferences(angles());
  std::size_t next = 1;
  const double start_sim = vp->time();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kTicks; ++k) {
    const auto tick_start = std::chrono::steady_clock::now();
    const JointArray measured = angles();
    if (!mover.busy() && next < poses.size()) {
      if (out.movements_done > 0 && mover.outcome() == motion::MovementOutcome::Reached) {
        ++out.reached;
      }
      mover.start(motion::MovementCommand::toAngles(poses[next++]), measured);
      ++out.movements_done;
    }
    const motion::MoverTick tick = mover.busy() ? mover.step(measured) : motion::MoverTick{};
    vp->send(tick.command.charge_uC);
    vp->setBrakes(tick.command.brakes_lock);
    vp->advance(kSamplePeriod);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - tick_start).count();
    out.timing.worst_tick_us = std::max(out.timing.worst_tick_us, us);
  }
  if (!mover.busy() && mover.outcome() == motion::MovementOutcome::Reached) {
    ++out.reached;
  }
  out.timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.timing.sim_s = vp->time() - start_sim;
  return out;
}

}  // namespace

int main() {
  std::printf("virtual patient: %d ticks of 40 ms (%.0f s trial) per run, 5 runs per subject\n", kTicks,
              kTrialSeconds);
  std::printf("%-6s %-8s %14s %14s %14s\n", "step", "subject", "us/tick mean", "us/tick worst",
              "real-time x");
  for (double step_s : {0.002, 0.004}) {
    std::vector<double> factors;
    for (const SubjectParams& s : cohortS1toS5()) {
      Measurement best;
      for (int repeat = 0; repeat < 5; ++repeat) {
        const Measurement m = runTrial(s, step_s);
        if (best.wall_s == 0.0 || m.wall_s < best.wall_s) {
          best = m;
        }
      }
      const double factor = best.sim_s / best.wall_s;
      factors.push_back(factor);
      std::printf("%4.0fms %-8s %14.2f %14.1f %14.0f\n", step_s * 1e3, s.name.c_str(),
                  best.wall_s / kTicks * 1e6, best.worst_tick_us, factor);
    }
    std::sort(factors.begin(), factors.end());
    std::printf("%4.0fms median real-time factor %.0fx (best of 5 runs per subject)\n", step_s * 1e3,
                factors[factors.size() / 2]);
  }
  std::printf(
      "\nengine in the loop (4 ms step): SequentialMover + RST/sign-integral laws driving the patient\n");
  std::printf("%-8s %14s %14s %14s %10s\n", "subject", "us/tick mean", "us/tick worst", "real-time x",
              "reached");
  for (const SubjectParams& s : cohortS1toS5()) {
    LoopMeasurement best;
    for (int repeat = 0; repeat < 3; ++repeat) {
      const LoopMeasurement m = runClosedLoop(s);
      if (best.timing.wall_s == 0.0 || m.timing.wall_s < best.timing.wall_s) {
        best = m;
      }
    }
    std::printf("%-8s %14.2f %14.1f %14.0f %7d/%d\n", s.name.c_str(), best.timing.wall_s / kTicks * 1e6,
                best.timing.worst_tick_us, best.timing.sim_s / best.timing.wall_s, best.reached,
                best.movements_done);
  }
  return 0;
}
