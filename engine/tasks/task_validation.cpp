#include "engine/tasks/task_validation.h"

#include <cmath>
#include <cstddef>

namespace reachstim::tasks {
namespace {

std::string stepLabel(const TaskDefinition& task, std::size_t i) {
  const TaskStep& s = task.steps[i];
  std::string label = "steps[" + std::to_string(i) + "] (" + name(s.kind);
  if (s.kind == StepKind::Move) {
    label += " '" + s.movement + "'";
  }
  return label + ")";
}

// Index of the Move step named `movement`, -1 when there is none.
int moveStepIndex(const TaskDefinition& task, const std::string& movement) {
  for (std::size_t i = 0; i < task.steps.size(); ++i) {
    if (task.steps[i].kind == StepKind::Move && task.steps[i].movement == movement) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void checkMove(const TaskDefinition& task, std::size_t i, std::vector<std::string>& problems) {
  const TaskStep& s = task.steps[i];
  const std::string label = stepLabel(task, i);
  if (!isValidName(s.movement)) {
    problems.push_back(label + ": movement name must be letters, digits, '_' or '-'");
  }
  for (std::size_t k = 0; k < i; ++k) {
    if (task.steps[k].kind == StepKind::Move && task.steps[k].movement == s.movement) {
      problems.push_back(label + ": duplicate movement name (also steps[" + std::to_string(k) + "])");
      break;
    }
  }
  const MoveTarget& t = s.target;
  switch (t.kind) {
    case TargetKind::Object:
    case TargetKind::Pose:
      if (!isValidName(t.name)) {
        problems.push_back(label + ": " + name(t.kind) + " name '" + t.name + "' is empty or invalid");
      }
      break;
    case TargetKind::RelativeTo: {
      const int ref = moveStepIndex(task, t.name);
      if (ref < 0) {
        problems.push_back(label + ": relative_to '" + t.name + "' names no movement of this task");
      } else if (ref >= static_cast<int>(i)) {
        problems.push_back(label + ": relative_to '" + t.name +
                           "' must name an earlier movement (it is steps[" + std::to_string(ref) + "])");
      }
      break;
    }
    case TargetKind::ShoulderBy:
    case TargetKind::ElbowBy:
      if (!std::isfinite(t.delta_rad) || std::abs(t.delta_rad) > kMaxAngleChangeRad) {
        problems.push_back(label + ": angle change must be finite and within +-180 deg");
      }
      break;
  }
  if (t.kind == TargetKind::Object || t.kind == TargetKind::RelativeTo) {
    if (!t.offset_g.allFinite() || t.offset_g.norm() > kMaxOffsetM) {
      problems.push_back(label + ": offset must be finite and at most 1 m long");
    }
  }
}

// A forward STOP jump skips steps; a later relative target must not depend on a skipped movement.
void checkForwardJump(const TaskDefinition& task, std::size_t confirm, std::size_t jump,
                      std::vector<std::string>& problems) {
  for (std::size_t k = jump; k < task.steps.size(); ++k) {
    const TaskStep& s = task.steps[k];
    if (s.kind != StepKind::Move || s.target.kind != TargetKind::RelativeTo) {
      continue;
    }
    const int ref = moveStepIndex(task, s.target.name);
    if (ref > static_cast<int>(confirm) && ref < static_cast<int>(jump)) {
      problems.push_back(stepLabel(task, confirm) + ": STOP jumps past movement '" + s.target.name +
                         "' that " + stepLabel(task, k) + " is relative to");
    }
  }
}

void checkConfirm(const TaskDefinition& task, std::size_t i, std::vector<std::string>& problems) {
  const TaskStep& s = task.steps[i];
  if (s.text_key.empty()) {
    problems.push_back(stepLabel(task, i) + ": a GO/STOP question needs a text key");
  }
  if (s.stop_goes_to.empty()) {
    return;
  }
  const int jump = moveStepIndex(task, s.stop_goes_to);
  if (jump < 0) {
    problems.push_back(stepLabel(task, i) + ": stop_goes_to '" + s.stop_goes_to +
                       "' names no movement of this task");
  } else if (jump > static_cast<int>(i)) {
    checkForwardJump(task, i, static_cast<std::size_t>(jump), problems);
  }
}

}  // namespace

bool isValidName(const std::string& name) {
  if (name.empty()) {
    return false;
  }
  for (const char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) {
      return false;
    }
  }
  return true;
}

std::vector<std::string> structuralProblems(const TaskDefinition& task) {
  std::vector<std::string> problems;
  if (!isValidName(task.name)) {
    problems.push_back("task name '" + task.name + "' must be letters, digits, '_' or '-'");
  }
  if (task.steps.empty()) {
    problems.push_back("task '" + task.name + "' has no steps");
    return problems;
  }
  bool anyMove = false;
  for (std::size_t i = 0; i < task.steps.size(); ++i) {
    switch (task.steps[i].kind) {
      case StepKind::Move:
        anyMove = true;
        checkMove(task, i, problems);
        break;
      case StepKind::HandAction:
        if (task.steps[i].text_key.empty()) {
          problems.push_back(stepLabel(task, i) + ": a hand action needs a text key");
        }
        break;
      case StepKind::Confirm:
        checkConfirm(task, i, problems);
        break;
    }
  }
  if (!anyMove) {
    problems.push_back("task '" + task.name + "' has no movements");
  }
  return problems;
}

std::vector<std::string> preflightProblems(const TaskDefinition& task, const TaskContext& context) {
  std::vector<std::string> problems = structuralProblems(task);
  for (std::size_t i = 0; i < task.steps.size(); ++i) {
    const TaskStep& s = task.steps[i];
    if (s.kind != StepKind::Move) {
      continue;
    }
    if (s.target.kind == TargetKind::Pose) {
      const auto pose = context.poses.find(s.target.name);
      if (pose == context.poses.end()) {
        problems.push_back(stepLabel(task, i) + ": pose '" + s.target.name + "' has not been taught");
      } else if (!std::isfinite(pose->second[0]) || !std::isfinite(pose->second[1]) ||
                 !std::isfinite(pose->second[2])) {
        problems.push_back(stepLabel(task, i) + ": pose '" + s.target.name + "' has non-finite angles");
      }
    } else if (s.target.kind == TargetKind::Object && !context.objects.contains(s.target.name)) {
      problems.push_back(stepLabel(task, i) + ": object '" + s.target.name + "' is not tracked");
    }
  }
  return problems;
}

namespace {
Result<Valid> joined(const std::vector<std::string>& problems) {
  if (problems.empty()) {
    return Valid{};
  }
  std::string message = problems.front();
  for (std::size_t i = 1; i < problems.size(); ++i) {
    message += "; " + problems[i];
  }
  return Error{message};
}
}  // namespace

Result<Valid> validate(const TaskDefinition& task) {
  return joined(structuralProblems(task));
}

Result<Valid> validate(const TaskDefinition& task, const TaskContext& context) {
  return joined(preflightProblems(task, context));
}

}  // namespace reachstim::tasks
