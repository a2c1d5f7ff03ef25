// Names of the state machine's enums, as they appear in events and trial reports.
#include "engine/tasks/task_state_machine.h"

namespace reachstim::tasks {

const char* name(TaskState state) {
  switch (state) {
    case TaskState::Unloaded:
      return "unloaded";
    case TaskState::Standby:
      return "standby";
    case TaskState::ConfirmingStart:
      return "confirming_start";
    case TaskState::WaitingForMover:
      return "waiting_for_mover";
    case TaskState::WaitingForHandAction:
      return "waiting_for_hand_action";
    case TaskState::WaitingForConfirmation:
      return "waiting_for_confirmation";
    case TaskState::Completed:
      return "completed";
    case TaskState::Stopped:
      return "stopped";
    case TaskState::Aborted:
      return "aborted";
    case TaskState::EmergencyStopped:
      return "emergency_stopped";
  }
  return "unknown";
}

const char* name(Question question) {
  switch (question) {
    case Question::None:
      return "none";
    case Question::Start:
      return "start";
    case Question::ConfirmCancel:
      return "confirm_cancel";
    case Question::GoStop:
      return "go_stop";
    case Question::HandAction:
      return "hand_action";
  }
  return "unknown";
}

const char* name(AbortReason reason) {
  switch (reason) {
    case AbortReason::None:
      return "none";
    case AbortReason::Requested:
      return "requested";
    case AbortReason::MovementFailed:
      return "movement_failed";
    case AbortReason::TargetUnresolvable:
      return "target_unresolvable";
  }
  return "unknown";
}

}  // namespace reachstim::tasks
