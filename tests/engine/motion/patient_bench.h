#pragma once
// Shared by the motion tests on the virtual patient: a calibrated subject and the loops that run one
// JointActivation (the other two brakes locked) or one SequentialMover movement on it, the way a plant
// test does: read the encoders, step the engine object, send its charges and brakes, advance.
// Test thread only; allocates.

#include "devices/sim/virtual_patient.h"
#include "engine/motion/joint_activation.h"
#include "engine/motion/sequential_mover.h"
#include "engine/setup/step_response_procedure.h"

#include <cmath>
#include <memory>
#include <vector>

namespace reachstim::motion_test {

using motion::JointActivation;
using motion::JointEnd;
using motion::JointPhase;
using motion::JointTick;
using motion::kDeg;

inline double deg(double rad) {
  return rad / kDeg;
}

// What the motion laws need from a set-up session.
struct Calibration {
  StimulationCalibration stimulation{};
  ArmGeometry arm;
  setup::ShoulderIdentification shoulder;
  std::vector<double> step_charges;  // the step response the shoulder was identified from
  std::vector<double> step_angles;
};

struct CalibratedSubject {
  sim::SubjectParams subject;
  std::unique_ptr<sim::VirtualPatient> patient;  // the one the step response ran on
  Calibration calibration;
};

// A fresh (unfatigued, unmoved) patient of the same subject, so each test starts from the same state
// whatever ran before it; the calibration applies to it unchanged.
inline std::unique_ptr<sim::VirtualPatient> freshPatient(const CalibratedSubject& calibrated) {
  auto created = sim::VirtualPatient::create(calibrated.subject);
  return created.ok() ? std::move(created.value()) : nullptr;
}

// Holds everything locked and unstimulated for `seconds`.
inline void holdLocked(sim::VirtualPatient& patient, double seconds) {
  for (double t = 0; t < seconds - 1e-9; t += kSamplePeriod) {
    patient.send(MuscleArray{});
    patient.setBrakes({true, true, true});
    patient.advance(kSamplePeriod);
  }
}

// Puts the arm at `pose` at rest with every brake locked and lets it settle.
inline void placeAt(sim::VirtualPatient& patient, const JointArray& pose) {
  patient.send(MuscleArray{});
  patient.setBrakes({true, true, true});
  patient.advance(0.2);
  patient.setPose(pose);
  holdLocked(patient, 0.5);
}

// The shoulder's step response (paper 2.5.2) recorded on the patient from the rest pose with the hand on
// the table, and its identification and controller design.
inline Result<setup::ShoulderIdentification> identifyShoulder(sim::VirtualPatient& patient,
                                                              const MuscleCalibration& medialDeltoid,
                                                              Calibration* recorded = nullptr) {
  placeAt(patient, {0.26, 0.0, 1.2});
  setup::StepResponseProcedure procedure;
  procedure.start(medialDeltoid);
  for (int k = 0; k < 2000 && procedure.state() != setup::StepResponseProcedure::State::Recorded &&
                  procedure.state() != setup::StepResponseProcedure::State::Stopped;
       ++k) {
    const ExoskeletonReading reading = patient.read();
    SensorFrame frame;
    frame.time_s = patient.time();
    frame.angles = reading.angles;
    frame.angles_valid = reading.valid;
    const ActuatorCommand command = procedure.step(frame);
    patient.send(command.charge_uC);
    patient.setBrakes(command.brakes_lock);
    patient.advance(kSamplePeriod);
  }
  holdLocked(patient, 1.0);
  if (recorded) {
    recorded->step_charges = procedure.charges();
    recorded->step_angles = procedure.angles();
  }
  return procedure.identify();
}

// The subject's virtual patient with the calibration a set-up session gives: each muscle's bounds as
// the threshold search of paper 2.3 finds them (the subject's true onset of motion and comfort limit),
// the true arm geometry (the kinematic calibration is tested in tests/engine/kinematics and
// tests/engine/setup), and the shoulder controller identified from a step response on this patient.
// Empty on failure.
inline CalibratedSubject calibrate(const char* name) {
  CalibratedSubject out;
  auto subject = sim::subjectPreset(name);
  if (!subject.ok()) {
    return out;
  }
  auto created = sim::VirtualPatient::create(*subject);
  if (!created.ok()) {
    return out;
  }
  Calibration calibration;
  for (Muscle m : kAllMuscles) {
    calibration.stimulation[index(m)] = {subject->motion_threshold_uC[index(m)],
                                         subject->max_tolerated_uC[index(m)]};
  }
  calibration.arm = {subject->upper_arm_length_m, subject->forearm_length_m, subject->humeral_rotation_rad};
  auto shoulder = identifyShoulder(*created.value(), muscle(calibration.stimulation, Muscle::DeltoidMedial),
                                   &calibration);
  if (!shoulder.ok()) {
    return out;
  }
  calibration.shoulder = *shoulder;
  out.subject = *subject;
  out.patient = std::move(created.value());
  out.calibration = calibration;
  return out;
}

// The sequential mover's set-up for the calibrated subject (default joint ranges and MotionConfig).
inline motion::MoverSetup moverSetup(const CalibratedSubject& s, bool slipCorrection) {
  motion::MoverSetup setup;
  setup.arm = s.calibration.arm;
  setup.stimulation = s.calibration.stimulation;
  setup.shoulder = s.calibration.shoulder.design;
  setup.config.slip_correction = slipCorrection;
  return setup;
}

struct ActivationRun {
  JointEnd end = JointEnd::None;
  std::vector<JointTick> ticks;
  std::vector<double> measured;      // the joint's encoder angle each tick
  std::vector<double> truth;         // the joint's true angle each tick
  double lastSignal = std::nan("");  // the signal of the last Active tick
  double measuredAtEnd = std::nan("");
  double trueAfterHold = std::nan("");  // true angle 1 s after the activation ended (brakes locked)
  int activeTicks = 0;
};

// One activation of `activation` (whose law drives `joint`) toward `target`; the other brakes stay
// locked. `during(tick)` may change the patient (faults) before each tick.
template <typename During>
ActivationRun runActivation(sim::VirtualPatient& patient, JointActivation& activation, Joint joint,
                            double target, During&& during, int maxTicks = 1500) {
  ActivationRun run;
  const std::size_t j = index(joint);
  activation.begin(target, patient.read().angles[j]);
  for (int i = 0; i < maxTicks && activation.busy(); ++i) {
    during(i);
    const ExoskeletonReading reading = patient.read();
    const JointTick tick = activation.step(reading.angles[j]);
    MuscleArray charges{};
    activation.law().applyCharges(tick.signal, charges);
    BrakeArray brakes{true, true, true};
    brakes[j] = tick.brake_locked;
    patient.send(charges);
    patient.setBrakes(brakes);
    patient.advance(kSamplePeriod);
    run.ticks.push_back(tick);
    run.measured.push_back(reading.angles[j]);
    run.truth.push_back(patient.trueAngles()[j]);
    if (tick.phase == JointPhase::Active) {
      ++run.activeTicks;
      run.lastSignal = tick.signal;
      run.measuredAtEnd = reading.angles[j];
    }
  }
  run.end = activation.end();
  holdLocked(patient, 1.0);
  run.trueAfterHold = patient.trueAngles()[j];
  return run;
}

inline ActivationRun runActivation(sim::VirtualPatient& patient, JointActivation& activation, Joint joint,
                                   double target) {
  return runActivation(patient, activation, joint, target, [](int) {});
}

struct MoverRun {
  bool started = false;
  std::vector<motion::MoverTick> ticks;
  std::vector<JointArray> measured;  // encoder angles each tick, before the step
  JointArray finalMeasured{};        // encoder angles after the movement ended
  JointArray finalTruth{};           // true angles 1 s after the movement ended (all locked)
};

// One movement of `mover` on the patient; `during(i)` may change the patient before tick i.
template <typename During>
MoverRun runMovement(sim::VirtualPatient& patient, motion::SequentialMover& mover,
                     const motion::MovementCommand& command, During&& during, int maxTicks = 6000,
                     int learningKey = -1) {
  MoverRun run;
  run.started = mover.start(command, patient.read().angles, learningKey);
  for (int i = 0; i < maxTicks && mover.busy(); ++i) {
    during(i);
    const ExoskeletonReading reading = patient.read();
    const motion::MoverTick tick = mover.step(reading.angles);
    patient.send(tick.command.charge_uC);
    patient.setBrakes(tick.command.brakes_lock);
    patient.advance(kSamplePeriod);
    run.ticks.push_back(tick);
    run.measured.push_back(reading.angles);
  }
  run.finalMeasured = patient.read().angles;
  holdLocked(patient, 1.0);
  run.finalTruth = patient.trueAngles();
  return run;
}

inline MoverRun runMovement(sim::VirtualPatient& patient, motion::SequentialMover& mover,
                            const motion::MovementCommand& command) {
  return runMovement(patient, mover, command, [](int) {});
}

// The joints in the order their activations began (a joint appears again for each correction).
inline std::vector<int> activationOrder(const MoverRun& run) {
  std::vector<int> order;
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    const auto& t = run.ticks[i];
    const bool begins = t.active_joint >= 0 && (i == 0 || run.ticks[i - 1].active_joint < 0 ||
                                                run.ticks[i - 1].phase == JointPhase::Locking);
    if (begins) {
      order.push_back(t.active_joint);
    }
  }
  return order;
}

}  // namespace reachstim::motion_test
