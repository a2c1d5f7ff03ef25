#include "app/bedside/setup_activities.h"

#include "app/bedside/simulated_setup.h"

#include <algorithm>
#include <cmath>

namespace reachstim::bedside {

namespace {

constexpr double kDeg = M_PI / 180.0;

bool handsBusy(HandsState s) {
  return s == HandsState::Guiding || s == HandsState::Locking;
}

Muscle muscleAt(int i) {
  return kAllMuscles[static_cast<std::size_t>(std::clamp(i, 0, static_cast<int>(kMuscleCount) - 1))];
}

}  // namespace

// --- thresholds ---

ThresholdActivity::ThresholdActivity(const Backends& backends, EmergencyStop& emergencyStop,
                                     const SafetyLimits& limits)
    : SupervisedActivity(ActivityKind::Thresholds, backends, emergencyStop, limits), procedure_(config_) {}

void ThresholdActivity::handle(const Command& command, const SensorFrame& frame, double now_s) noexcept {
  const bool ramping = procedure_.state() == setup::ThresholdProcedure::State::Ramping;
  switch (static_cast<SetupCommand>(command.kind)) {
    case SetupCommand::PlaceArm:
      if (!ramping) {
        hands_.place(command.values, command.argument != 0, now_s);
      }
      break;
    case SetupCommand::StartMuscle:
      if (!ramping && !handsBusy(hands_.state())) {
        const Muscle m = muscleAt(command.argument);
        procedure_.start(m);
        startAngle_ = frame.angles[index(setup::jointOf(m))];
      }
      break;
    case SetupCommand::MotionVisible:
      procedure_.motionVisible();
      break;
    case SetupCommand::MaximumTolerated:
      procedure_.maximumTolerated();
      break;
    case SetupCommand::StopRamp:
      procedure_.stop();
      break;
    default:
      break;
  }
}

ActuatorCommand ThresholdActivity::propose(const SensorFrame& frame, double) noexcept {
  lastAngle_ = frame.angles[index(setup::jointOf(procedure_.muscle()))];
  return procedure_.step(frame);
}

int ThresholdActivity::activeJoint() const noexcept {
  return procedure_.state() == setup::ThresholdProcedure::State::Ramping && !procedure_.holding()
             ? static_cast<int>(index(setup::jointOf(procedure_.muscle())))
             : -1;
}

void ThresholdActivity::fill(ActivityStatus& status) const noexcept {
  ThresholdStatus& t = status.thresholds;
  const Muscle m = procedure_.muscle();
  t.state = static_cast<int>(procedure_.state());
  t.muscle = static_cast<int>(index(m));
  t.charge_uC = procedure_.charge();
  t.moved_rad = motionDirection(m) * (lastAngle_ - startAngle_);
  // The cue the headless set-up's therapist uses too (findThresholds): the contraction is seen
  // under the skin, often before the joint moves (paper 2.3, "onset of a visible muscle contraction").
  // Only a simulated patient shows these cues; at a real bedside the therapist watches and listens.
  const bool ramping = procedure_.state() == setup::ThresholdProcedure::State::Ramping;
  const PatientCues* cues = backends_.cues;
  t.contraction_visible = ramping && cues && cues->activation(m) > SimulatedSetupOptions{}.visible_activation;
  t.patient_says_max = ramping && cues && procedure_.charge() >= cues->toleratedCharge_uC(m);
  t.at_search_limit = procedure_.charge() >= config_.search_limit_uC - 1e-9;
  t.holding = ramping && procedure_.holding();
  for (Muscle each : kAllMuscles) {
    t.threshold_found[index(each)] = procedure_.thresholdFound(each);
    t.maximum_found[index(each)] = procedure_.maximumFound(each);
    t.brake_limited[index(each)] = procedure_.brakeLimited(each);
  }
  t.found = procedure_.result();
  t.complete = procedure_.complete();
}

// --- 12 poses ---

PoseActivity::PoseActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits,
                           std::vector<Eigen::Vector3d> suggested)
    : SupervisedActivity(ActivityKind::Poses, backends, emergencyStop, limits) {
  if (suggested.size() > static_cast<std::size_t>(kMaxPoses)) {
    suggested.resize(kMaxPoses);
  }
  procedure_.configure(std::move(suggested));
}

void PoseActivity::handle(const Command& command, const SensorFrame&, double now_s) noexcept {
  switch (static_cast<SetupCommand>(command.kind)) {
    case SetupCommand::PlaceArm:
      hands_.place(command.values, command.argument != 0, now_s);
      break;
    case SetupCommand::RecordPose:
      procedure_.record(command.argument);
      break;
    case SetupCommand::LockAndLetGo:
      hands_.lockAndLetGo(now_s);
      break;
    default:
      break;
  }
}

ActuatorCommand PoseActivity::propose(const SensorFrame& frame, double now_s) noexcept {
  const int recording = procedure_.recordingPose();
  const bool resting = recording >= 0 && procedure_.loading(recording) == setup::PoseLoading::RestingInShells;
  // Brakes released while the hands move or hold the arm; locked while a pose records resting.
  const ActuatorCommand free = procedure_.step(frame);
  const bool fellBack = resting && procedure_.loading(recording) == setup::PoseLoading::CarriedByHands;
  if (fellBack && backends_.hands) {
    hands_.place(frame.angles, false, now_s);  // the brakes could not hold it: the therapist takes the arm
  }
  if (!backends_.hands) {
    // The therapist's own hands: the brakes hold the arm unless released for placement (which then
    // overrides this proposal in SupervisedActivity::decide).
    return ActuatorCommand::safe();
  }
  // Nobody holds the arm: the brakes hold it instead of letting it sink.
  return recording >= 0 || hands_.state() != HandsState::Off ? free : ActuatorCommand::safe();
}

void PoseActivity::fill(ActivityStatus& status) const noexcept {
  PoseStatus& p = status.poses;
  p.count = procedure_.poseCount();
  p.next_pending = procedure_.nextPending();
  p.recording = procedure_.recordingPose();
  const auto& recorded = procedure_.recorded();
  for (int i = 0; i < p.count; ++i) {
    const auto state = procedure_.state(i);
    PoseSlot& slot = p.poses[static_cast<std::size_t>(i)];
    slot.state = static_cast<std::uint8_t>(state);
    slot.hand_held = procedure_.loading(i) == setup::PoseLoading::CarriedByHands;
    const CalibrationPose& pose = recorded[static_cast<std::size_t>(i)];
    slot.angles = {pose.angles.x(), pose.angles.y(), pose.angles.z()};
    slot.hand_k = {pose.hand_k.x(), pose.hand_k.y(), pose.hand_k.z()};
  }
}

// --- step response ---

StepActivity::StepActivity(const Backends& backends, EmergencyStop& emergencyStop, const SafetyLimits& limits,
                           const MuscleCalibration& medialDeltoid)
    : SupervisedActivity(ActivityKind::StepResponse, backends, emergencyStop, limits),
      medialDeltoid_(medialDeltoid) {}

void StepActivity::handle(const Command& command, const SensorFrame&, double now_s) noexcept {
  const bool running = procedure_.running();
  switch (static_cast<SetupCommand>(command.kind)) {
    case SetupCommand::PlaceArm:
      if (!running) {
        hands_.place(command.values, command.argument != 0, now_s);
      }
      break;
    case SetupCommand::StartStep:
      if (!running && !handsBusy(hands_.state())) {
        procedure_.start(medialDeltoid_);
      }
      break;
    case SetupCommand::StopStep:
      procedure_.stop();
      break;
    default:
      break;
  }
}

ActuatorCommand StepActivity::propose(const SensorFrame& frame, double) noexcept {
  return procedure_.step(frame);
}

bool StepActivity::busy() const noexcept {
  return procedure_.running();
}

int StepActivity::activeJoint() const noexcept {
  using S = setup::StepResponseProcedure::State;
  return procedure_.state() == S::Holding || procedure_.state() == S::Stepping ||
                 procedure_.state() == S::Lowering
             ? static_cast<int>(index(Joint::ShoulderElevation))
             : -1;
}

void StepActivity::fill(ActivityStatus& status) const noexcept {
  status.step.state = static_cast<int>(procedure_.state());
  status.step.progress = procedure_.progress();
  status.step.low_uC = procedure_.lowCharge();
  status.step.high_uC = procedure_.highCharge();
}

// --- teach-in ---

void TeachActivity::handle(const Command& command, const SensorFrame&, double now_s) noexcept {
  switch (static_cast<SetupCommand>(command.kind)) {
    case SetupCommand::PlaceArm:
      if (taught_.teaching < 0) {
        hands_.place(command.values, command.argument != 0, now_s);
      }
      break;
    case SetupCommand::Teach:
      if (!handsBusy(hands_.state()) && (command.argument == kTeachRest || command.argument == kTeachMouth)) {
        recording_.start();
        taught_.teaching = command.argument;
      }
      break;
    default:
      break;
  }
}

ActuatorCommand TeachActivity::propose(const SensorFrame& frame, double now_s) noexcept {
  if (taught_.teaching >= 0) {
    const auto which = static_cast<std::size_t>(taught_.teaching);
    const auto state = recording_.step(frame);
    if (state == setup::TeachRecording::State::Slid) {
      taught_.cannot_hold[which] = true;
      taught_.taught[which] = false;  // the pose asked for is not where the arm stays
      taught_.slid_joint[which] = recording_.slidJoint();
      taught_.slid_rad[which] = recording_.slid_rad();
      taught_.teaching = -1;
      hands_.place(frame.angles, false, now_s);  // the therapist takes the arm before it slides on
    } else if (state == setup::TeachRecording::State::Taught) {
      const Eigen::Vector3d mean = recording_.meanAngles();
      taught_.angles[which] = {mean.x(), mean.y(), mean.z()};
      taught_.taught[which] = true;
      taught_.cannot_hold[which] = false;
      taught_.teaching = -1;
    }
  }
  return ActuatorCommand::safe();
}

void TeachActivity::fill(ActivityStatus& status) const noexcept {
  status.teach = taught_;
}

}  // namespace reachstim::bedside
