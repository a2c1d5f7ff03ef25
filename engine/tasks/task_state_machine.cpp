#include "engine/tasks/task_state_machine.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace reachstim::tasks {
namespace {

using motion::MovementCommand;
using motion::MovementOutcome;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* outcomeName(MovementOutcome outcome) {
  switch (outcome) {
    case MovementOutcome::Reached:
      return "reached";
    case MovementOutcome::Saturated:
      return "saturated";
    case MovementOutcome::TimedOut:
      return "timed_out";
    case MovementOutcome::OffTarget:
      return "off_target";
    case MovementOutcome::Unreachable:
      return "unreachable";
    case MovementOutcome::Aborted:
      return "aborted";
  }
  return "unknown";
}

bool finite(const JointArray& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

// Index of `name` in `names`, -1 when absent. Real-time safe (compares, never allocates).
int find(const std::vector<std::string>& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

TaskStateMachine::TaskStateMachine(TaskEventSink& events) : events_(events) {}

Result<Valid> TaskStateMachine::load(const TaskDefinition& task, const TaskContext& context) {
  if (running() || state_ == TaskState::EmergencyStopped) {
    return Error{std::string("cannot load task '") + task.name + "' while the machine is " + name(state_)};
  }
  Result<Valid> valid = validate(task);
  if (!valid) {
    return valid;
  }
  task_ = task;
  const std::size_t n = task_.steps.size();
  refs_.assign(n, -1);
  step_movement_.assign(n, -1);
  movement_steps_.clear();
  object_names_.clear();
  object_positions_.clear();
  poses_.clear();
  std::vector<std::string> move_names;
  for (std::size_t i = 0; i < n; ++i) {
    if (task_.steps[i].kind == StepKind::Move) {
      step_movement_[i] = static_cast<int>(movement_steps_.size());
      movement_steps_.push_back(static_cast<int>(i));
      move_names.push_back(task_.steps[i].movement);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const TaskStep& s = task_.steps[i];
    if (s.kind == StepKind::Confirm && !s.stop_goes_to.empty()) {
      refs_[i] = movement_steps_[static_cast<std::size_t>(find(move_names, s.stop_goes_to))];
    }
    if (s.kind != StepKind::Move) {
      continue;
    }
    switch (s.target.kind) {
      case TargetKind::Object: {
        int slot = find(object_names_, s.target.name);
        if (slot < 0) {
          slot = static_cast<int>(object_names_.size());
          object_names_.push_back(s.target.name);
          const auto known = context.objects.find(s.target.name);
          object_positions_.push_back(known != context.objects.end() ? known->second
                                                                     : Eigen::Vector3d(kNaN, kNaN, kNaN));
        }
        refs_[i] = slot;
        break;
      }
      case TargetKind::Pose:
        if (const auto known = context.poses.find(s.target.name); known != context.poses.end()) {
          refs_[i] = static_cast<int>(poses_.size());
          poses_.push_back(known->second);
        }
        break;
      case TargetKind::RelativeTo:
        refs_[i] = movement_steps_[static_cast<std::size_t>(find(move_names, s.target.name))];
        break;
      case TargetKind::ShoulderBy:
      case TargetKind::ElbowBy:
        break;
    }
  }
  ends_.assign(movement_steps_.size(), MovementEnd{});
  abort_reason_ = AbortReason::None;
  error_[0] = '\0';
  step_ = -1;
  command_out_ = false;
  setState(last_time_s_, TaskState::Standby);
  return Valid{};
}

bool TaskStateMachine::setObjectPosition(std::string_view object, const Eigen::Vector3d& p_g) {
  const int slot = find(object_names_, object);
  if (slot < 0) {
    return false;
  }
  object_positions_[static_cast<std::size_t>(slot)] = p_g;
  return true;
}

bool TaskStateMachine::start(double now_s) {
  if (state_ != TaskState::Standby && state_ != TaskState::Completed && state_ != TaskState::Stopped &&
      state_ != TaskState::Aborted) {
    return false;
  }
  for (MovementEnd& end : ends_) {
    end = MovementEnd{};  // a new run: relative targets must not use the previous run's ends
  }
  abort_reason_ = AbortReason::None;
  error_[0] = '\0';
  step_ = -1;
  command_out_ = false;
  setState(now_s, TaskState::ConfirmingStart);
  return true;
}

bool TaskStateMachine::answer(double now_s, Answer answer) {
  const bool go = answer == Answer::Go;
  if (state_ == TaskState::ConfirmingStart) {
    events_.push(Event::make(now_s, EventKind::Confirmation, "%s task %s", go ? "confirmed" : "cancelled",
                             task_.name.c_str()));
    if (go) {
      enterStep(now_s, 0);
    } else {
      setState(now_s, TaskState::Standby);
    }
    return true;
  }
  if (state_ != TaskState::WaitingForConfirmation) {
    return false;
  }
  const TaskStep& step = task_.steps[static_cast<std::size_t>(step_)];
  events_.push(
      Event::make(now_s, EventKind::Confirmation, "%s: %s", go ? "GO" : "STOP", step.text_key.c_str()));
  if (go) {
    enterStep(now_s, step_ + 1);
  } else if (refs_[static_cast<std::size_t>(step_)] >= 0) {
    enterStep(now_s, refs_[static_cast<std::size_t>(step_)]);
  } else {
    setState(now_s, TaskState::Stopped);
  }
  return true;
}

std::optional<motion::MovementCommand> TaskStateMachine::takeMovement(double now_s) {
  if (state_ != TaskState::WaitingForMover || command_out_) {
    return std::nullopt;
  }
  const TaskStep& step = task_.steps[static_cast<std::size_t>(step_)];
  MovementCommand command;
  if (!resolve(now_s, step, refs_[static_cast<std::size_t>(step_)], command)) {
    return std::nullopt;
  }
  command_out_ = true;
  if (command.kind == motion::MovementKind::HandToPosition) {
    events_.push(Event::make(now_s, EventKind::PhaseChange, "movement %s started: hand to %.3f %.3f %.3f",
                             step.movement.c_str(), command.target_g.x(), command.target_g.y(),
                             command.target_g.z()));
  } else {
    events_.push(Event::make(now_s, EventKind::PhaseChange, "movement %s started: %s", step.movement.c_str(),
                             name(step.target.kind)));
  }
  return command;
}

bool TaskStateMachine::movementFinished(double now_s, motion::MovementOutcome outcome,
                                        const Eigen::Vector3d& reached_g, const JointArray& reached_angles) {
  if (state_ != TaskState::WaitingForMover || !command_out_) {
    return false;
  }
  command_out_ = false;
  const TaskStep& step = task_.steps[static_cast<std::size_t>(step_)];
  MovementEnd& end = ends_[static_cast<std::size_t>(step_movement_[static_cast<std::size_t>(step_)])];
  end.valid = true;
  end.outcome = outcome;
  end.reached_g = reached_g;
  end.reached_angles = reached_angles;
  events_.push(Event::make(now_s, EventKind::PhaseChange, "movement %s ended: %s", step.movement.c_str(),
                           outcomeName(outcome)));
  if (outcome == MovementOutcome::Unreachable || outcome == MovementOutcome::Aborted) {
    const char* why =
        outcome == MovementOutcome::Unreachable ? "' is unreachable" : "' was aborted by the mover";
    abortWith(now_s, AbortReason::MovementFailed, "movement '", step.movement.c_str(), why);
    return true;
  }
  enterStep(now_s, step_ + 1);
  return true;
}

bool TaskStateMachine::handActionDone(double now_s) {
  if (state_ != TaskState::WaitingForHandAction) {
    return false;
  }
  events_.push(Event::make(now_s, EventKind::Info, "hand %s done",
                           name(task_.steps[static_cast<std::size_t>(step_)].hand)));
  enterStep(now_s, step_ + 1);
  return true;
}

void TaskStateMachine::emergencyStop(double now_s) {
  if (state_ == TaskState::EmergencyStopped) {
    return;
  }
  const TaskStep* step = currentStep();
  events_.push(Event::make(now_s, EventKind::EmergencyStop, "emergency stop in %s (steps[%d] %s)",
                           name(state_), step != nullptr ? step_ : -1,
                           step != nullptr ? name(step->kind) : "none"));
  command_out_ = false;
  setState(now_s, TaskState::EmergencyStopped);
}

bool TaskStateMachine::abort(double now_s) {
  if (!running()) {
    return false;
  }
  abortWith(now_s, AbortReason::Requested, "aborted by request in '", name(state_), "'");
  return true;
}

bool TaskStateMachine::reset(double now_s) {
  if (running()) {
    return false;
  }
  abort_reason_ = AbortReason::None;
  error_[0] = '\0';
  step_ = -1;
  command_out_ = false;
  setState(now_s, task_.steps.empty() ? TaskState::Unloaded : TaskState::Standby);
  return true;
}

Question TaskStateMachine::question() const {
  switch (state_) {
    case TaskState::Standby:
    case TaskState::Completed:
    case TaskState::Stopped:
    case TaskState::Aborted:
      return Question::Start;
    case TaskState::ConfirmingStart:
      return Question::ConfirmCancel;
    case TaskState::WaitingForConfirmation:
      return Question::GoStop;
    case TaskState::WaitingForHandAction:
      return Question::HandAction;
    case TaskState::Unloaded:
    case TaskState::WaitingForMover:
    case TaskState::EmergencyStopped:
      return Question::None;
  }
  return Question::None;
}

std::string_view TaskStateMachine::questionText() const {
  switch (question()) {
    case Question::Start:
    case Question::ConfirmCancel:
      return task_.title.empty() ? std::string_view(task_.name) : std::string_view(task_.title);
    case Question::GoStop:
    case Question::HandAction:
      return task_.steps[static_cast<std::size_t>(step_)].text_key;
    case Question::None:
      return {};
  }
  return {};
}

bool TaskStateMachine::running() const {
  return state_ == TaskState::ConfirmingStart || state_ == TaskState::WaitingForMover ||
         state_ == TaskState::WaitingForHandAction || state_ == TaskState::WaitingForConfirmation;
}

const TaskStep* TaskStateMachine::currentStep() const {
  const int i = stepIndex();
  return i >= 0 ? &task_.steps[static_cast<std::size_t>(i)] : nullptr;
}

int TaskStateMachine::movementIndex() const {
  return state_ == TaskState::WaitingForMover ? step_movement_[static_cast<std::size_t>(step_)] : -1;
}

std::string_view TaskStateMachine::movementName(int index) const {
  if (index < 0 || index >= movementCount()) {
    return {};
  }
  return task_.steps[static_cast<std::size_t>(movement_steps_[static_cast<std::size_t>(index)])].movement;
}

const MovementEnd& TaskStateMachine::movementEnd(int index) const {
  if (index < 0 || index >= movementCount()) {
    return no_end_;
  }
  return ends_[static_cast<std::size_t>(index)];
}

void TaskStateMachine::enterStep(double now_s, int step) {
  command_out_ = false;
  if (step >= static_cast<int>(task_.steps.size())) {
    step_ = -1;
    setState(now_s, TaskState::Completed);
    return;
  }
  step_ = step;
  switch (task_.steps[static_cast<std::size_t>(step)].kind) {
    case StepKind::Move:
      setState(now_s, TaskState::WaitingForMover);
      break;
    case StepKind::HandAction:
      setState(now_s, TaskState::WaitingForHandAction);
      break;
    case StepKind::Confirm:
      setState(now_s, TaskState::WaitingForConfirmation);
      break;
  }
}

// Every call is reported, also WaitingForMover -> WaitingForMover: each step is its own phase.
void TaskStateMachine::setState(double now_s, TaskState next) {
  state_ = next;
  last_time_s_ = now_s;
  const TaskStep* step = currentStep();
  if (step == nullptr) {
    events_.push(Event::make(now_s, EventKind::PhaseChange, "task %s: %s", task_.name.c_str(), name(next)));
    return;
  }
  const char* label = step->kind == StepKind::Move ? step->movement.c_str() : step->text_key.c_str();
  events_.push(Event::make(now_s, EventKind::PhaseChange, "task %s: %s steps[%d] %s %s", task_.name.c_str(),
                           name(next), step_, name(step->kind), label));
}

void TaskStateMachine::abortWith(double now_s, AbortReason reason, const char* prefix, const char* name,
                                 const char* suffix) {
  abort_reason_ = reason;
  command_out_ = false;
  std::snprintf(error_.data(), error_.size(), "%s%s%s", prefix, name, suffix);
  events_.push(Event::make(now_s, EventKind::PhaseChange, "%s", error_.data()));  // reason: see the text
  setState(now_s, TaskState::Aborted);
}

bool TaskStateMachine::resolve(double now_s, const TaskStep& step, int ref, motion::MovementCommand& out) {
  const MoveTarget& t = step.target;
  const char* name = t.name.c_str();
  const auto slot = static_cast<std::size_t>(ref);
  switch (t.kind) {
    case TargetKind::Object:
      if (ref < 0 || !object_positions_[slot].allFinite()) {
        abortWith(now_s, AbortReason::TargetUnresolvable, "object '", name, "' has no valid position");
        return false;
      }
      out = MovementCommand::handTo(object_positions_[slot] + t.offset_g);
      return true;
    case TargetKind::Pose:
      if (ref < 0 || !finite(poses_[slot])) {
        abortWith(now_s, AbortReason::TargetUnresolvable, "pose '", name, "' has not been taught");
        return false;
      }
      out = MovementCommand::toAngles(poses_[slot]);
      return true;
    case TargetKind::RelativeTo: {
      const MovementEnd& end = ends_[static_cast<std::size_t>(step_movement_[slot])];
      if (!end.valid || !end.reached_g.allFinite()) {
        abortWith(now_s, AbortReason::TargetUnresolvable, "movement '", name, "' has no reached position");
        return false;
      }
      out = MovementCommand::handTo(end.reached_g + t.offset_g);
      return true;
    }
    case TargetKind::ShoulderBy:
      out = MovementCommand::shoulderBy(t.delta_rad);
      return true;
    case TargetKind::ElbowBy:
      out = MovementCommand::elbowBy(t.delta_rad);
      return true;
  }
  return false;
}

}  // namespace reachstim::tasks
