#pragma once
// The drinking task of resources/tasks/drinking.json, built in code so the engine tests need no file
// loader, plus a context with a cup and the taught rest and mouth poses.

#include "engine/tasks/task_context.h"
#include "engine/tasks/task_definition.h"

#include <numbers>

namespace reachstim::tasks::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline TaskDefinition drinkingTask() {
  const Eigen::Vector3d up10(0, 0, 0.10);
  TaskDefinition t;
  t.name = "drinking";
  t.title = "Drink from a cup";
  t.steps = {
      TaskStep::move("above_object", MoveTarget::object("cup", up10)),
      TaskStep::move("object", MoveTarget::object("cup")),
      TaskStep::handAction(HandAction::Close),
      TaskStep::move("lift", MoveTarget::shoulderBy(10 * kDeg)),
      TaskStep::move("mouth", MoveTarget::pose("mouth")),
      TaskStep::confirm("drinking.finished"),
      TaskStep::move("above_table", MoveTarget::relativeTo("object", up10)),
      TaskStep::move("place", MoveTarget::relativeTo("object", Eigen::Vector3d(0, 0, 0.01))),
      TaskStep::handAction(HandAction::Open),
      TaskStep::move("retract", MoveTarget::elbowBy(20 * kDeg)),
      TaskStep::move("rest", MoveTarget::pose("rest")),
  };
  return t;
}

inline const Eigen::Vector3d kCup(0.45, -0.10, -0.22);
inline constexpr JointArray kRestPose{0.05, 0.0, 0.10};
inline constexpr JointArray kMouthPose{0.60, 0.35, 2.10};

inline TaskContext drinkingContext() {
  TaskContext c;
  c.poses["rest"] = kRestPose;
  c.poses["mouth"] = kMouthPose;
  c.objects["cup"] = kCup;
  return c;
}

}  // namespace reachstim::tasks::testing
