#pragma once
// What the current engine activity publishes once per tick for the GUI (through a LatestValue box):
// the devices, the safety latch, the therapist's simulated hands and the procedure's own state and
// progress. One fixed-size, trivially copyable struct for every activity; each fills its own section.

#include "app/bedside/simulated_hands.h"
#include "engine/common/arm.h"
#include "engine/common/stimulation_calibration.h"
#include "engine/tasks/task_state_machine.h"

#include <array>
#include <cstdint>

namespace reachstim::bedside {

enum class ActivityKind : std::uint8_t { Hold, Thresholds, Poses, StepResponse, TeachIn, Trial };

inline constexpr int kMaxPoses = 16;
inline constexpr int kTeachRest = 0;
inline constexpr int kTeachMouth = 1;

struct ThresholdStatus {
  int state = 0;    // setup::ThresholdProcedure::State
  int muscle = -1;  // index(Muscle) being ramped (or last ramped)
  double charge_uC = 0.0;
  double moved_rad = 0.0;            // joint motion since the ramp started, in the muscle's direction
  bool patient_says_max = false;     // the virtual patient says "that's enough" (its tolerance)
  bool contraction_visible = false;  // the ramped muscle visibly contracts (what the therapist sees)
  bool at_search_limit = false;
  bool holding = false;  // the joint moved far enough; its brake holds it while the ramp goes on
  std::array<bool, kMuscleCount> threshold_found{};
  std::array<bool, kMuscleCount> maximum_found{};
  std::array<bool, kMuscleCount> brake_limited{};  // its maximum is where it slipped its locked brake
  StimulationCalibration found{};
  bool complete = false;  // ThresholdProcedure::complete()
};

struct PoseSlot {
  std::uint8_t state = 0;  // setup::PoseCalibrationProcedure::PoseState
  bool hand_held = false;  // the brakes could not hold it resting: it records held by the hands
  std::array<double, 3> angles{};
  std::array<double, 3> hand_k{};
};

struct PoseStatus {
  int count = 0;
  int recording = -1;
  int next_pending = -1;
  std::array<PoseSlot, kMaxPoses> poses{};
};

struct StepStatus {
  int state = 0;  // setup::StepResponseProcedure::State
  double progress = 0.0;
  double low_uC = 0.0;
  double high_uC = 0.0;
};

struct TeachStatus {
  int teaching = -1;  // kTeachRest / kTeachMouth while averaging
  std::array<bool, 2> taught{};
  std::array<JointArray, 2> angles{};
  // The last teaching of that pose found it cannot be held (setup::HoldingCheck): which joint slid how far.
  std::array<bool, 2> cannot_hold{};
  std::array<Joint, 2> slid_joint{};
  std::array<double, 2> slid_rad{};
};

struct TrialStatus {
  tasks::TaskState task = tasks::TaskState::Unloaded;
  tasks::Question question = tasks::Question::None;
  int movement = -1;  // ordinal of the current Move step, -1 otherwise
  int step = -1;      // index of the current step in the task definition, -1 outside the steps
  bool paused = false;
  bool simulated_user = false;
  std::int64_t finished_tick = -1;      // first tick after which the run had ended (its last record)
  std::array<double, 2> intensities{};  // stored shoulder / elbow intensities for the next trial
  bool moving = false;                  // a movement is under way; target_angles is where it goes
  JointArray target_angles{};           // the movement's joint targets (rad), shown in the arm view
};

struct ActivityStatus {
  std::uint32_t activity = 0;  // id of the activity that published it
  ActivityKind kind = ActivityKind::Hold;
  std::uint64_t ticks = 0;  // ticks the activity has run
  double time_s = 0.0;      // activity time of the last tick
  bool latched = false;     // the safety supervisor holds the safe state
  bool stimulator_ack = true;
  bool angles_valid = false;
  bool tracker_fresh = false;
  JointArray angles{};
  MuscleArray charge_uC{};
  BrakeArray brakes_locked{true, true, true};    // as commanded in this tick
  BrakeArray brakes_reported{true, true, true};  // as the exoskeleton reported them at the start of it
  HandsState hands = HandsState::Off;
  bool hands_timed_out = false;
  bool placement_released = false;     // the therapist released the brakes for placement
  double placement_remaining_s = 0.0;  // until they lock again by themselves
  bool placement_timed_out = false;    // the last release ended by the timeout
  std::uint32_t commands = 0;          // therapist commands taken from the mailbox so far
  std::array<char, 96> fault{};        // the latched fault's reason
  ThresholdStatus thresholds;
  PoseStatus poses;
  StepStatus step;
  TeachStatus teach;
  TrialStatus trial;
};

}  // namespace reachstim::bedside
