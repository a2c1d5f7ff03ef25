#include "engine/tasks/task_definition.h"

#include <utility>

namespace reachstim::tasks {

MoveTarget MoveTarget::object(std::string object, const Eigen::Vector3d& offset) {
  MoveTarget t;
  t.kind = TargetKind::Object;
  t.name = std::move(object);
  t.offset_g = offset;
  return t;
}

MoveTarget MoveTarget::pose(std::string pose) {
  MoveTarget t;
  t.kind = TargetKind::Pose;
  t.name = std::move(pose);
  return t;
}

MoveTarget MoveTarget::relativeTo(std::string movement, const Eigen::Vector3d& offset) {
  MoveTarget t;
  t.kind = TargetKind::RelativeTo;
  t.name = std::move(movement);
  t.offset_g = offset;
  return t;
}

MoveTarget MoveTarget::shoulderBy(double delta_rad) {
  MoveTarget t;
  t.kind = TargetKind::ShoulderBy;
  t.delta_rad = delta_rad;
  return t;
}

MoveTarget MoveTarget::elbowBy(double delta_rad) {
  MoveTarget t;
  t.kind = TargetKind::ElbowBy;
  t.delta_rad = delta_rad;
  return t;
}

TaskStep TaskStep::move(std::string movement, MoveTarget target) {
  TaskStep s;
  s.kind = StepKind::Move;
  s.movement = std::move(movement);
  s.target = std::move(target);
  return s;
}

TaskStep TaskStep::handAction(HandAction action, std::string text_key) {
  TaskStep s;
  s.kind = StepKind::HandAction;
  s.hand = action;
  if (text_key.empty()) {
    text_key = action == HandAction::Open ? kDefaultOpenHandText : kDefaultCloseHandText;
  }
  s.text_key = std::move(text_key);
  return s;
}

TaskStep TaskStep::confirm(std::string text_key, std::string stop_goes_to) {
  TaskStep s;
  s.kind = StepKind::Confirm;
  s.text_key = std::move(text_key);
  s.stop_goes_to = std::move(stop_goes_to);
  return s;
}

const char* name(TargetKind kind) {
  switch (kind) {
    case TargetKind::Object:
      return "object";
    case TargetKind::Pose:
      return "pose";
    case TargetKind::RelativeTo:
      return "relative_to";
    case TargetKind::ShoulderBy:
      return "shoulder_by";
    case TargetKind::ElbowBy:
      return "elbow_by";
  }
  return "unknown";
}

const char* name(StepKind kind) {
  switch (kind) {
    case StepKind::Move:
      return "move";
    case StepKind::HandAction:
      return "hand";
    case StepKind::Confirm:
      return "confirm";
  }
  return "unknown";
}

const char* name(HandAction action) {
  return action == HandAction::Open ? "open" : "close";
}

}  // namespace reachstim::tasks
