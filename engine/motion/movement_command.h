#pragma once
// The central controller's movement commands (paper section 2.5) and what the mover reports back.

#include "engine/common/arm.h"

#include <Eigen/Core>

namespace reachstim::motion {

enum class MovementKind {
  HandToPosition,  // command 1: move the hand to a 3D position (global frame), via inverse kinematics
  ShoulderBy,      // command 2: change the shoulder flexion/extension angle theta_u by delta_rad
  ElbowBy,         // command 3: change the elbow angle theta_f by delta_rad
  ToJointAngles,   // a taught pose (rest, mouth) stored as angular references (paper 2.5.1)
};

struct MovementCommand {
  MovementKind kind = MovementKind::ToJointAngles;
  Eigen::Vector3d target_g{0, 0, 0};  // HandToPosition
  double delta_rad = 0.0;             // ShoulderBy, ElbowBy
  JointArray angles{};                // ToJointAngles

  static MovementCommand handTo(const Eigen::Vector3d& p) {
    MovementCommand c;
    c.kind = MovementKind::HandToPosition;
    c.target_g = p;
    return c;
  }
  static MovementCommand shoulderBy(double delta) {
    MovementCommand c;
    c.kind = MovementKind::ShoulderBy;
    c.delta_rad = delta;
    return c;
  }
  static MovementCommand elbowBy(double delta) {
    MovementCommand c;
    c.kind = MovementKind::ElbowBy;
    c.delta_rad = delta;
    return c;
  }
  static MovementCommand toAngles(const JointArray& a) {
    MovementCommand c;
    c.kind = MovementKind::ToJointAngles;
    c.angles = a;
    return c;
  }
};

enum class MovementOutcome {
  Reached,      // every joint ended by the |error| < 1 deg rule or was already there
  Saturated,    // at least one joint ended because its control signal stayed saturated for > 2 s
  TimedOut,     // at least one joint ended by the 15 s time-out
  OffTarget,    // beyond the paper: a joint ended off its target by more than the slip threshold (a brake
                // slip that was not, or could not be, corrected)
  Unreachable,  // the target is outside the workspace: nothing moved
  Aborted,      // stopped by the user, the therapist or the safety supervisor
};

}  // namespace reachstim::motion
