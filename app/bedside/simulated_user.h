#pragma once
// The person in the exoskeleton, simulated for demonstrations and tests on the virtual patient: answers
// START and every confirmation after the time a gaze selection takes, and reports each hand action done
// after the time a hand needs. The same policy, with the same timing, as the headless trial in
// app/bedside/headless_trial.cpp, so that a trial run from the GUI with the simulated user reproduces
// the headless trial tick for tick. While paused it answers nothing.
//
// Tick thread only (between ArmSystem ticks, as the headless trial's predicate runs). ArmSystem::post()
// takes the mailbox's producer mutex, which only another producer (the GUI) can hold, for a few
// instructions; acceptable for a simulated user, which exists on the virtual patient only.

#include "app/bedside/arm_system.h"

namespace reachstim::bedside {

struct SimulatedUserTiming {
  double answer_dwell_s = 1.0;  // gaze dwell + confirmation
  double hand_action_s = 1.5;   // the user opens or closes the hand
};

class SimulatedUser {
 public:
  explicit SimulatedUser(const SimulatedUserTiming& timing = {}) : timing_(timing) {}

  // Tick thread; after the tick at time now_s. Posts at most one answer.
  void afterTick(ArmSystem& system, double now_s, bool paused);

 private:
  SimulatedUserTiming timing_;
  tasks::Question asked_ = tasks::Question::None;
  double askedAt_s_ = 0.0;
};

}  // namespace reachstim::bedside
