#pragma once
// A task is data: an ordered list of steps the Central Controller walks through (paper sections 2.1,
// 2.5). Built by the task file loader (app/tasks) or by code; checked by validate() before it runs.
// Global frame (engine/kinematics/arm_geometry.h): origin in the shoulder, x forward, z up. Metres,
// radians.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace reachstim::tasks {

// Where a Move step sends the arm. Resolved when the movement starts, not when the task is loaded:
// objects move, and relative targets need where an earlier movement really ended.
enum class TargetKind {
  Object,      // a tracked object's position + offset_g (e.g. 0.10 m above the cup)
  Pose,        // a taught pose (joint angles), e.g. "rest", "mouth"
  RelativeTo,  // where the earlier movement `name` ended (reached hand position) + offset_g
  ShoulderBy,  // change theta_u by delta_rad (paper command 2)
  ElbowBy,     // change theta_f by delta_rad (paper command 3)
};

struct MoveTarget {
  TargetKind kind = TargetKind::Pose;
  std::string name;                   // object, pose or movement name (Object, Pose, RelativeTo)
  Eigen::Vector3d offset_g{0, 0, 0};  // Object, RelativeTo; m, global frame
  double delta_rad = 0.0;             // ShoulderBy, ElbowBy

  // Factories for code-built tasks and the file loader. Any thread; allocate (set-up only).
  static MoveTarget object(std::string object, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
  static MoveTarget pose(std::string pose);
  static MoveTarget relativeTo(std::string movement, const Eigen::Vector3d& offset);
  static MoveTarget shoulderBy(double delta_rad);
  static MoveTarget elbowBy(double delta_rad);
};

enum class HandAction { Open, Close };

enum class StepKind {
  Move,        // a named arm movement, executed by the sequential mover
  HandAction,  // the user opens/closes the hand; the task waits until it is reported done
  Confirm,     // a GO/STOP question on the gaze screen
};

struct TaskStep {
  StepKind kind = StepKind::Move;

  // Move: the movement's name is a contract (trial reports' `movement` column).
  std::string movement;
  MoveTarget target;

  // HandAction
  HandAction hand = HandAction::Close;

  // HandAction and Confirm: the text key shown on the gaze screen (translated by the GUI).
  std::string text_key;

  // Confirm: GO continues with the next step. STOP jumps to the Move step named here, or, when
  // empty, ends the task in state Stopped with every brake holding the arm where it is.
  std::string stop_goes_to;

  // Factories; handAction() fills in the default text key. Any thread; allocate (set-up only).
  static TaskStep move(std::string movement, MoveTarget target);
  static TaskStep handAction(HandAction action, std::string text_key = {});
  static TaskStep confirm(std::string text_key, std::string stop_goes_to = {});
};

struct TaskDefinition {
  std::string name;   // id, e.g. "drinking"; also the resource file's base name
  std::string title;  // human-readable, e.g. "Drink from a cup"
  std::vector<TaskStep> steps;
};

// Text keys used when a HandAction step names none.
inline constexpr const char* kDefaultOpenHandText = "hand.open";
inline constexpr const char* kDefaultCloseHandText = "hand.close";

// File/report names of the enums ("object", "hand", "open", ...). Any thread; real-time safe.
const char* name(TargetKind kind);
const char* name(StepKind kind);
const char* name(HandAction action);

}  // namespace reachstim::tasks
