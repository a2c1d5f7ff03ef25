#include "app/bedside/arm_system.h"

#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/inverse_kinematics.h"

#include <cmath>
#include <cstring>

namespace reachstim::bedside {

namespace {
std::array<double, 3> toArray(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

ArmSystem::ArmSystem(Stimulator& stimulator, Exoskeleton& exoskeleton, HandTracker& tracker,
                     EmergencyStop& emergencyStop, const ArmSystemSetup& setup)
    : setup_(setup), step_(stimulator, exoskeleton, tracker, emergencyStop, setup.safety) {
  mover_.configure(setup_.mover);
  mover_.setStoredIntensities(setup_.shoulder_intensity_uC, setup_.elbow_intensity_uC);
  mover_.setLearning(setup_.learning);
  fatigue_.configure(setup_.mover.stimulation, setup_.shoulder_model, setup_.shoulder_baseline_rad,
                     setup_.fatigue);
  fatigue_.setBaseline(setup_.fatigue_baseline);
  correction_.configure(setup_.tracker_correction, setup_.kinematics.arm, setup_.mover.limits,
                        setup_.kinematics.tracker, setup_.mover.config.tolerance_rad);
}

Result<tasks::Valid> ArmSystem::load(const tasks::TaskDefinition& task, const tasks::TaskContext& context) {
  auto loaded = task_.load(task, context);
  if (mover_.learning().bindTask(task.name)) {
    fatigue_.setBaseline({});  // what another task taught, and needed, does not apply
  }
  objectNames_.clear();
  for (const auto& [name, position] : context.objects) {
    objectNames_.push_back(name);
  }
  taskState_.store(task_.state(), std::memory_order_release);
  question_.store(task_.question(), std::memory_order_release);
  return loaded;
}

void ArmSystem::publish(const Event& event) {
  events_.tryPush(event);
  if (setup_.recording) {
    recordEvents_.tryPush(event);
  }
}

trials::MovementResult toMovementResult(const MovementReport& m, std::string_view name) {
  trials::MovementResult r;
  r.name = std::string(name);
  r.start_s = m.start_s;
  r.end_s = m.end_s;
  r.active_s = m.active_s;
  r.target_g = Eigen::Vector3d(m.target_g.data());
  r.exo_g = Eigen::Vector3d(m.exo_g.data());
  r.tracker_g = Eigen::Vector3d(m.tracker_g.data());
  r.tracker_valid = m.tracker_valid;
  r.slips = m.slips;
  r.corrections = m.corrections;
  r.outcome = m.outcome;
  return r;
}

int ArmSystem::objectSlot(std::string_view name) const {
  for (std::size_t i = 0; i < objectNames_.size(); ++i) {
    if (objectNames_[i] == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool ArmSystem::post(TaskCommand command, int argument, const Eigen::Vector3d& values) {
  Command c;
  c.kind = static_cast<std::uint16_t>(command);
  c.argument = argument;
  c.values = {values.x(), values.y(), values.z()};
  return mailbox_.post(c);
}

Eigen::Vector3d ArmSystem::handFromAngles(const JointArray& angles) const {
  return forwardKinematics(setup_.kinematics.arm, Eigen::Vector3d(angles[0], angles[1], angles[2]));
}

void ArmSystem::applyCommands(double now_s) {
  Command commands[16];
  const std::size_t n = mailbox_.drain(commands, 16);
  for (std::size_t i = 0; i < n; ++i) {
    const Command& c = commands[i];
    if (c.is(CommandKind::TherapistReset)) {
      step_.therapistReset();
      task_.reset(now_s);
      continue;
    }
    switch (static_cast<TaskCommand>(c.kind)) {
      case TaskCommand::Start:
        task_.start(now_s);
        break;
      case TaskCommand::AnswerGo:
        task_.answer(now_s, tasks::Answer::Go);
        break;
      case TaskCommand::AnswerStop:
        task_.answer(now_s, tasks::Answer::Stop);
        break;
      case TaskCommand::HandActionDone:
        task_.handActionDone(now_s);
        break;
      case TaskCommand::Abort:
        mover_.abort();
        task_.abort(now_s);
        break;
      case TaskCommand::SetObject:
        if (c.argument >= 0 && c.argument < static_cast<int>(objectNames_.size())) {
          task_.setObjectPosition(objectNames_[static_cast<std::size_t>(c.argument)],
                                  Eigen::Vector3d(c.values[0], c.values[1], c.values[2]));
        }
        break;
      case TaskCommand::MoveHand:
        handMovePending_ = true;
        handTarget_g_ = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
        break;
    }
  }
}

bool ArmSystem::startHandMove(double now_s, const SensorFrame& frame) {
  handMovePending_ = false;
  if (movementRunning_ || task_.running() || step_.latched()) {
    publish(Event::make(now_s, EventKind::Info, "move_hand refused: %s",
                        step_.latched() ? "safe state" : "a movement or task is running"));
    return false;
  }
  const auto command = motion::MovementCommand::handTo(handTarget_g_);
  if (!frame.angles_valid || !mover_.start(command, frame.angles)) {
    publish(Event::make(now_s, EventKind::Info, "move_hand refused: %.70s",
                        frame.angles_valid ? mover_.failureReason() : "no valid joint angles"));
    return false;
  }
  linkMovement_ = true;
  movementRunning_ = true;
  movementTargets_ = mover_.targets();
  publish(Event::make(now_s, EventKind::PhaseChange, "move_hand to %.3f %.3f %.3f started", handTarget_g_.x(),
                      handTarget_g_.y(), handTarget_g_.z()));
  return true;
}

void ArmSystem::startMovementIfDue(double now_s, const SensorFrame& frame) {
  if (handMovePending_ && startHandMove(now_s, frame)) {
    return;
  }
  if (movementRunning_ || task_.state() != tasks::TaskState::WaitingForMover) {
    return;
  }
  const auto command = task_.takeMovement(now_s);
  if (!command) {
    return;  // unresolvable target: the task machine aborted with an event
  }
  current_ = MovementReport{};
  current_.movement = task_.movementIndex();
  current_.start_s = now_s;
  const motion::MovementCommand placed = placementOf(*command, current_.movement);
  bool shifted = placed.target_g != command->target_g;
  bool started = frame.angles_valid && mover_.start(placed, frame.angles, current_.movement);
  if (!started && shifted) {
    shifted = false;  // the offset left the workspace: placed at the movement's own target
    started = mover_.start(*command, frame.angles, current_.movement);
  }
  if (!started) {
    publish(Event::make(now_s, EventKind::SafetyFault, "movement refused: %.70s",
                        frame.angles_valid ? mover_.failureReason() : "no valid joint angles"));
    task_.movementFinished(now_s, motion::MovementOutcome::Unreachable, handFromAngles(frame.angles),
                           frame.angles);
    return;
  }
  // The movement's own target, not where a learned offset placed the exoskeleton: both errors count from it.
  movementTargets_ = mover_.targets();
  if (shifted) {
    const IkSolution own = solveInverseKinematics(setup_.mover.arm, command->target_g,
                                                  Eigen::Vector3d(frame.angles.data()), setup_.mover.limits);
    if (own.ok) {
      movementTargets_ = {own.angles[0], own.angles[1], own.angles[2]};
    }
  }
  const Eigen::Vector3d target = handFromAngles(movementTargets_);
  current_.target_g = toArray(target);
  correction_.beginMovement(target);
  handTarget_ = command->kind == motion::MovementKind::HandToPosition;
  trackerWithin_ = false;
  aimCorrected_ = false;
  placedActive_s_ = 0.0;
  placedSlips_ = 0;
  placedCorrections_ = 0;
  placedOutcome_ = motion::MovementOutcome::Reached;
  movementRunning_ = true;
  publish(Event::make(now_s, EventKind::PhaseChange, "movement %d started", current_.movement));
}

void ArmSystem::finishMovement(double now_s, const SensorFrame& frame) {
  movementRunning_ = false;
  if (linkMovement_) {  // not a step of the task: no report row, the task goes on as it was
    linkMovement_ = false;
    publish(
        Event::make(now_s, EventKind::PhaseChange, "move_hand ended: %s", trials::name(mover_.outcome())));
    return;
  }
  current_.end_s = now_s;
  current_.active_s = placedActive_s_ + mover_.activeSeconds();
  const Eigen::Vector3d exo = handFromAngles(frame.angles);
  current_.exo_g = toArray(exo);
  current_.tracker_valid = lastTracker_.valid && now_s - lastTracker_.time_s <= setup_.tracker_stale_s;
  if (current_.tracker_valid) {
    current_.tracker_g = toArray(setup_.kinematics.tracker.toGlobal(lastTracker_.hand_k));
  }
  current_.slips = placedSlips_ + mover_.slips();
  current_.corrections = placedCorrections_ + mover_.corrections();
  current_.outcome = mover_.outcome();
  const bool shortOfIt = placedOutcome_ == motion::MovementOutcome::Saturated ||
                         placedOutcome_ == motion::MovementOutcome::TimedOut;
  if (shortOfIt && (current_.outcome == motion::MovementOutcome::Reached ||
                    current_.outcome == motion::MovementOutcome::OffTarget)) {
    current_.outcome = placedOutcome_;  // a correction after it does not hide that a joint fell short
  }
  learnPlacement();
  movements_.tryPush(current_);
  warnOfFatigue(now_s, fatigue_.endMovement(current_.movement));
  publish(Event::make(now_s, EventKind::PhaseChange, "movement %d ended", current_.movement));
  task_.movementFinished(now_s, current_.outcome, exo, frame.angles);
}

// The joints of a task movement are placed: true while the tracker check gathers samples or a correction
// it asked for moves the joints again (tracker_correction.h), false once the movement may end.
bool ArmSystem::closingByTracker(double now_s, const SensorFrame& frame) {
  const motion::MovementOutcome placed = mover_.outcome();
  if (linkMovement_ || !setup_.tracker_correction.enabled || step_.latched() ||
      task_.state() != tasks::TaskState::WaitingForMover || placed == motion::MovementOutcome::Aborted ||
      placed == motion::MovementOutcome::Unreachable) {
    checkingTracker_ = false;  // stopped or refused: nothing to correct
    return false;
  }
  if (!checkingTracker_) {
    checkingTracker_ = true;
    correction_.beginCheck(now_s);
  }
  const motion::TrackerCheck verdict = correction_.check(now_s, frame.tracker, frame.angles);
  if (verdict == motion::TrackerCheck::Gathering) {
    return true;
  }
  checkingTracker_ = false;
  const double error_cm = 100.0 * correction_.errorMeters();
  if (verdict == motion::TrackerCheck::Within) {
    trackerWithin_ = true;
    return false;
  }
  if (verdict != motion::TrackerCheck::Correct) {
    publish(Event::make(now_s, EventKind::Info, "no tracker correction of movement %d (%.1f cm): %s",
                        current_.movement, error_cm, motion::name(verdict)));
    return false;
  }
  placedActive_s_ += mover_.activeSeconds();
  placedSlips_ += mover_.slips();
  placedCorrections_ += mover_.corrections();
  if (placed == motion::MovementOutcome::TimedOut ||
      (placed == motion::MovementOutcome::Saturated && placedOutcome_ != motion::MovementOutcome::TimedOut)) {
    placedOutcome_ = placed;  // the worst that fell short: timed out over saturated
  }
  // Not a learning key: a correction's small step says nothing about what the whole movement needs.
  if (!mover_.start(motion::MovementCommand::toAngles(correction_.correctedAngles()), frame.angles)) {
    publish(Event::make(now_s, EventKind::Info, "tracker correction of movement %d refused: %.70s",
                        current_.movement, mover_.failureReason()));
    return false;
  }
  // Which joints move, e.g. "theta_f" or "phi_u+theta_f", so the record shows what a correction cost.
  char joints[32] = "";
  for (Joint j : kAllJoints) {
    if (std::abs(correction_.correctedAngles()[index(j)] - frame.angles[index(j)]) >=
        setup_.mover.config.tolerance_rad) {
      std::strncat(joints, joints[0] ? "+" : "", sizeof joints - std::strlen(joints) - 1);
      std::strncat(joints, name(j).data(), sizeof joints - std::strlen(joints) - 1);
    }
  }
  aimOffset_ = handFromAngles(correction_.correctedAngles()) - Eigen::Vector3d(current_.target_g.data());
  aimCorrected_ = true;
  publish(Event::make(now_s, EventKind::Info, "tracker correction of movement %d: %.1f cm, moving %s",
                      current_.movement, error_cm, joints));
  return true;
}

motion::MovementCommand ArmSystem::placementOf(const motion::MovementCommand& command, int movement) const {
  const motion::LearnedOffset* learned = mover_.learning().trackerOffset(movement);
  if (!setup_.tracker_correction.enabled || !setup_.mover.config.learning || !learned ||
      command.kind != motion::MovementKind::HandToPosition) {
    return command;
  }
  return motion::MovementCommand::handTo(command.target_g + Eigen::Vector3d(learned->offset_m.data()));
}

// The aim of the correction after which the tracker saw the hand within the threshold is where the next
// repetition of this movement is placed at once (movement_learning.h LearnedOffset). The aim, not where the
// exoskeleton landed: the landing's own error (the mover's 1 deg) would add up from one repetition to the
// next. A movement that needed no correction keeps what it was placed by.
void ArmSystem::learnPlacement() {
  if (!setup_.tracker_correction.enabled || !setup_.mover.config.learning || !handTarget_ ||
      !trackerWithin_ || !aimCorrected_) {
    return;
  }
  mover_.learning().learnTrackerOffset(current_.movement, {aimOffset_.x(), aimOffset_.y(), aimOffset_.z()},
                                       setup_.tracker_correction.max_offset_m);
}

void ArmSystem::warnOfFatigue(double now_s, const motion::FatigueVerdict& verdict) {
  for (Muscle m : kAllMuscles) {
    if (verdict.low_headroom[index(m)]) {
      publish(Event::make(now_s, EventKind::FatigueWarning,
                          "%s headroom %.0f %% in movement %d, %.0f %% more charge than its first time",
                          name(m).data(), 100.0 * verdict.headroom[index(m)], current_.movement,
                          100.0 * verdict.growth[index(m)]));
    }
  }
  if (verdict.model_drift) {
    publish(Event::make(now_s, EventKind::FatigueWarning,
                        "shoulder model error %.1fx its set-up value in movement %d (warn above %.1fx)",
                        verdict.error_ratio, current_.movement, setup_.fatigue.max_error_ratio));
  }
}

void ArmSystem::tick(const TickContext& context) noexcept {
  step_.run(context, *this);
}

ActuatorCommand ArmSystem::decide(const SensorFrame& frame, const TickContext& context) noexcept {
  const double now = context.now_s;
  if (frame.tracker.valid) {
    lastTracker_ = frame.tracker;
  }
  applyCommands(now);
  startMovementIfDue(now, frame);

  moved_ = mover_.step(frame.angles, movementRunning_ || !paused_);
  if (movementRunning_) {
    fatigue_.sample(moved_.command.charge_uC, frame.angles[index(Joint::ShoulderElevation)],
                    moved_.active_joint == static_cast<int>(index(Joint::ShoulderElevation)) &&
                        moved_.phase == motion::JointPhase::Active);
  }
  for (Joint j : kAllJoints) {
    if (moved_.slipped[index(j)]) {
      publish(Event::make(now, EventKind::BrakeSlip, "brake slip on %s", name(j).data()));
    }
  }
  return moved_.command;
}

void ArmSystem::publish(const SupervisedOutput& output, TelemetryRecord& record,
                        const TickContext& context) noexcept {
  const double now = context.now_s;
  if (hasEvent(output.event)) {
    publish(output.event);
  }
  if (output.latched && task_.state() != tasks::TaskState::EmergencyStopped) {
    mover_.abort();
    task_.emergencyStop(now);  // in any state, so nothing offers START until the therapist resets
  }
  // A movement whose joints are all within tolerance at its start ends in start() itself: the mover was
  // never busy, and the task must still hear that it ended (it waited for the trial's time limit before).
  // With the tracker correction, the placed joints are checked against the tracker before the end.
  const bool ended = movementRunning_ && !mover_.busy() && !closingByTracker(now, output.frame);
  const bool taskMovement = (movementRunning_ || ended) && !linkMovement_;
  if (ended) {
    finishMovement(now, output.frame);
  }

  record.reference = moved_.reference;
  record.movement = taskMovement ? current_.movement : -1;
  movement_.store(!movementRunning_ ? -1
                  : linkMovement_   ? kLinkMovement
                                    : current_.movement,
                  std::memory_order_release);
  record.active_joint = moved_.active_joint;
  record.phase = static_cast<std::int32_t>(moved_.phase);
  telemetry_.tryPush(record);
  if (setup_.recording) {
    recordTelemetry_.tryPush(record);
  }

  taskState_.store(task_.state(), std::memory_order_release);
  question_.store(task_.question(), std::memory_order_release);
}

}  // namespace reachstim::bedside
