#pragma once
// Beyond the paper: trial-to-trial learning of the feed-forward start charges (iterative learning control
// in the spirit of the Southampton upper-limb FES work, Freeman, Hughes et al.: a repeated task's input is
// updated from the previous repetition's outcome). The sign-integral joints (rotation 2.5.4, elbow 2.5.5)
// spend most of a movement integrating from their start charge up to the charge at which the joint begins
// to move. For each movement of a task and each of those joints the table keeps the charge that movement
// needed when its joint started moving in the previous repetitions; the next repetition ramps to it with
// the brake locked (as the elbow's ramp-up of 2.5.5 does) and integrates on from there.
//
// Update per repetition k (gain g, MotionConfig::learning_gain): s_1 = onset_1, s_{k+1} = s_k + g (onset_k -
// s_k), where onset_k is the signal a muscle delay before the joint had moved 1 deg toward its target. A
// repetition whose joint ended off its target moves s back halfway toward the law's own start (the paper's
// rule), so learning never trades accuracy for time. Every value is clamped to the joint's calibrated
// range (the law's bounds), and the safety supervisor bounds the charges again.
//
// The table lives as long as its owner keeps it: the trial runner carries it across the repetitions of
// one run (`reachstim-cli trial --repeat`), the GUI across the trials of a set-up; it is not stored in
// the calibration (a new session starts afresh: electrodes and fatigue differ from day to day).
// Plain data of fixed size. One owner thread at a time (the tick during a trial, its owner between
// trials); real-time safe.

#include "engine/common/arm.h"

#include <array>
#include <string_view>

namespace reachstim::motion {

struct LearnedStart {
  bool known = false;
  double start_uC = 0.0;  // signed for the rotation's virtual actuation u_r
  int updates = 0;        // repetitions that updated it
};

// Beyond the paper (issue 14): where the exoskeleton had to place the hand, relative to a movement's
// target, for the tracker to see the hand within the tracker correction's threshold of it
// (tracker_correction.h). The next repetition is placed there at once, so it needs no correction: the arm's
// play in the shells and the camera's offset repeat from one repetition to the next. Global frame, metres.
struct LearnedOffset {
  bool known = false;
  std::array<double, 3> offset_m{0, 0, 0};
};

class MovementLearning {
 public:
  static constexpr int kMaxMovements = 32;

  // Binds the table to a task; a different task clears it (and returns true). Any owner thread; real-time
  // safe.
  bool bindTask(std::string_view taskName);
  void clear();

  // The learned start of a movement's joint, or nullptr when nothing is known yet.
  const LearnedStart* find(int movement, int joint) const;
  // One repetition's observation: the joint started to move at onset_uC (kept within [lo, hi]).
  void learn(int movement, int joint, double onset_uC, double gain, double lo_uC, double hi_uC);
  // The joint ended off its target: halfway back toward the law's own start `default_uC`.
  void backOff(int movement, int joint, double default_uC);
  // The learned placement offset of a movement, or nullptr when nothing is known yet.
  const LearnedOffset* trackerOffset(int movement) const;
  // A repetition ended with the tracker within the threshold with the exoskeleton `offset_m` from the
  // target; a norm over `max_m` (or not finite) is not learned.
  void learnTrackerOffset(int movement, const std::array<double, 3>& offset_m, double max_m);
  int updates() const { return updates_; }

 private:
  LearnedStart* slot(int movement, int joint);

  std::array<std::array<LearnedStart, kJointCount>, kMaxMovements> table_{};
  std::array<LearnedOffset, kMaxMovements> offsets_{};
  std::array<char, 64> task_{};
  int updates_ = 0;
};

}  // namespace reachstim::motion
