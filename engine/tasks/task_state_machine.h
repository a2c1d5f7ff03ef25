#pragma once
// The Central Controller's finite state machine (paper section 2.1): it walks a TaskDefinition step
// by step, turns Move steps into MovementCommands for the sequential mover, waits for the user's hand
// actions and GO/STOP answers, and publishes what happened as Events.
//
// States (TaskState):
//   Unloaded                no task; load() one.
//   Standby                 a task is loaded; the gaze screen offers START.
//   ConfirmingStart         START was selected; the user confirms (GO) or cancels (STOP -> Standby).
//   WaitingForMover         a Move step: its command waits in takeMovement(), then the mover runs it
//                           until movementFinished().
//   WaitingForHandAction    the user opens/closes the hand; handActionDone() continues.
//   WaitingForConfirmation  a GO/STOP question; GO continues, STOP follows the step's stop_goes_to.
//   Completed               every step is done.
//   Stopped                 the user answered STOP on a question without stop_goes_to; the arm stays
//                           where it is, held by the brakes.
//   Aborted                 abort(), a movement that ended Unreachable/Aborted, or a target that
//                           could not be resolved; abortReason() and errorText() say which.
//   EmergencyStopped        emergencyStop() from any state; only reset() leaves it.
// Completed, Stopped and Aborted offer START again (a new run of the same task); EmergencyStopped
// needs the therapist's reset() first.
//
// Threading: the machine has one owner thread (the tick thread in the product, the test thread in
// tests). Other threads (GUI, gaze, UDP) reach it through the runtime's command queue. load() and the
// constructor allocate; every other method is real-time safe (no allocation, no blocking).

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/motion/movement_command.h"
#include "engine/tasks/task_context.h"
#include "engine/tasks/task_definition.h"
#include "engine/tasks/task_events.h"
#include "engine/tasks/task_validation.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reachstim::tasks {

enum class TaskState {
  Unloaded,
  Standby,
  ConfirmingStart,
  WaitingForMover,
  WaitingForHandAction,
  WaitingForConfirmation,
  Completed,
  Stopped,
  Aborted,
  EmergencyStopped,
};

// What the gaze screen asks the user right now.
enum class Question {
  None,           // nothing to answer (a movement is running, or the task is over/unloaded)
  Start,          // the standby screen's START icon
  ConfirmCancel,  // confirm or cancel the selected task (answer Go = confirm, Stop = cancel)
  GoStop,         // a GO/STOP question of a Confirm step
  HandAction,     // open/close the hand, then it is reported done
};

enum class Answer { Go, Stop };

enum class AbortReason {
  None,
  Requested,           // abort() by the therapist or the trial
  MovementFailed,      // the mover reported Unreachable or Aborted
  TargetUnresolvable,  // unknown pose/object, no valid position, relative to a movement not ended
};

// Where a movement ended, as the mover reported it.
struct MovementEnd {
  bool valid = false;  // the movement has finished at least once in this run
  motion::MovementOutcome outcome = motion::MovementOutcome::Reached;
  Eigen::Vector3d reached_g{0, 0, 0};  // hand position, global frame, m
  JointArray reached_angles{};         // rad
};

class TaskStateMachine {
 public:
  // Owner thread; not real-time safe. `events` must outlive the machine.
  explicit TaskStateMachine(TaskEventSink& events);

  // Owner thread; allocates (set-up only). Refused while a task is running or emergency-stopped.
  // Structural problems (validate()) are refused; unknown poses/objects are accepted and abort the
  // task when their movement starts (run preflightProblems() before offering START).
  Result<Valid> load(const TaskDefinition& task, const TaskContext& context);

  // Owner thread; real-time safe. A new tracker position for an object the task refers to (global
  // frame). False when the task names no such object.
  bool setObjectPosition(std::string_view object, const Eigen::Vector3d& p_g);

  // Owner thread; real-time safe. The user selected START: Standby/Completed/Stopped/Aborted ->
  // ConfirmingStart. False (and no change) in any other state.
  bool start(double now_s);

  // Owner thread; real-time safe. Answers ConfirmCancel or GoStop; false when no question is open.
  bool answer(double now_s, Answer answer);

  // Owner thread; real-time safe. In WaitingForMover, resolves the step's target now (objects move;
  // relative targets need where an earlier movement ended) and hands out its command once. An
  // unresolvable target aborts the task (TargetUnresolvable) and returns nothing.
  std::optional<motion::MovementCommand> takeMovement(double now_s);

  // Owner thread; real-time safe. The mover finished the taken command. Reached, Saturated and
  // TimedOut continue with the next step; Unreachable and Aborted abort the task. False (ignored)
  // when no command is out, e.g. a late report after abort().
  bool movementFinished(double now_s, motion::MovementOutcome outcome, const Eigen::Vector3d& reached_g,
                        const JointArray& reached_angles);

  // Owner thread; real-time safe. The hand action of the current step is done; false otherwise.
  bool handActionDone(double now_s);

  // Owner thread; real-time safe. From any state -> EmergencyStopped (the gaze icon, a button, UDP, the
  // supervisor). The caller also stops stimulation; this only stops the task.
  void emergencyStop(double now_s);

  // Owner thread; real-time safe. ConfirmingStart/WaitingFor* -> Aborted (Requested); false otherwise.
  bool abort(double now_s);

  // Owner thread; real-time safe. The therapist's explicit reset: any state that is not running ->
  // Standby (Unloaded when no task is loaded). False while running: abort() first.
  bool reset(double now_s);

  // Owner thread; real-time safe (all queries below).
  TaskState state() const { return state_; }
  AbortReason abortReason() const { return abort_reason_; }
  const char* errorText() const { return error_.data(); }  // why the task aborted, "" otherwise
  Question question() const;
  // The text key of the open question: the task's title for Start/ConfirmCancel, the step's text key
  // for GoStop/HandAction, empty for None.
  std::string_view questionText() const;
  bool running() const;                 // ConfirmingStart or WaitingFor*
  const TaskStep* currentStep() const;  // nullptr outside WaitingFor*
  int stepIndex() const { return running() && state_ != TaskState::ConfirmingStart ? step_ : -1; }
  int movementIndex() const;  // ordinal of the current Move step (telemetry `movement`), -1 otherwise
  int movementCount() const { return static_cast<int>(movement_steps_.size()); }
  std::string_view movementName(int index) const;   // "" when out of range
  const MovementEnd& movementEnd(int index) const;  // invalid entry when out of range
  std::string_view taskName() const { return task_.name; }
  const TaskDefinition& task() const { return task_; }

 private:
  void enterStep(double now_s, int step);
  void setState(double now_s, TaskState next);
  // Sets errorText() to prefix + name + suffix (fixed buffer, truncated) and enters Aborted.
  void abortWith(double now_s, AbortReason reason, const char* prefix, const char* name, const char* suffix);
  bool resolve(double now_s, const TaskStep& step, int ref, motion::MovementCommand& out);

  TaskEventSink& events_;
  TaskDefinition task_;
  TaskState state_ = TaskState::Unloaded;
  AbortReason abort_reason_ = AbortReason::None;
  std::array<char, 96> error_{};
  int step_ = -1;
  bool command_out_ = false;  // the current Move step's command was taken and not yet finished
  double last_time_s_ = 0.0;

  // Resolved at load: per step the object slot, pose slot or referenced step (-1 = unknown).
  std::vector<int> refs_;
  std::vector<int> step_movement_;   // step -> movement ordinal, -1 for non-Move steps
  std::vector<int> movement_steps_;  // movement ordinal -> step
  std::vector<MovementEnd> ends_;    // per movement ordinal
  std::vector<std::string> object_names_;
  std::vector<Eigen::Vector3d> object_positions_;  // NaN until the tracker reported one
  std::vector<JointArray> poses_;
  MovementEnd no_end_{};  // what movementEnd() returns for a bad index
};

// Report/event names ("waiting_for_mover", "go_stop", ...). Any thread; real-time safe.
const char* name(TaskState state);
const char* name(Question question);
const char* name(AbortReason reason);

}  // namespace reachstim::tasks
