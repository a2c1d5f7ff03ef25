#pragma once
// "Release brakes for placement": on an exoskeleton without simulated hands (real hardware), the
// therapist places the arm with their own hands while the brakes are released, and the brakes lock again
// when the therapist says so, after kTimeout_s at the latest (a forgotten toggle or a frozen GUI cannot
// leave the arm free), and at once on any safety stop (SupervisedActivity calls lock() in the tick that
// latches; the supervisor's safe command has locked the brakes in that same tick already). While released,
// nothing is stimulated. The request is only a proposal: it reaches the brakes through the one
// SupervisedStep like every other command.
//
// States: Locked -> Released (therapist) -> Locked (therapist, timeout, safety stop).
// Tick thread only; real-time safe.

#include "engine/common/tick_io.h"

namespace reachstim::bedside {

class PlacementBrakes {
 public:
  static constexpr double kTimeout_s = 30.0;  // long enough to place the arm, short enough to notice

  // Tick thread. The therapist releases the brakes (again: restarts the timeout).
  void release(double now_s);
  // Tick thread. The therapist, a safety stop or the end of the activity locks them.
  void lock();
  // Tick thread. While released: `command` becomes nothing stimulated, every brake released; returns true
  // then. Locks (and returns false) once the timeout has run out.
  bool step(double now_s, ActuatorCommand& command);

  bool released() const { return released_; }
  // Seconds until the automatic lock while released, else 0.
  double remaining_s(double now_s) const;
  // Whether the last release ended by the timeout (until the next release).
  bool timedOut() const { return timedOut_; }

 private:
  bool released_ = false;
  bool timedOut_ = false;
  double since_s_ = 0.0;
};

}  // namespace reachstim::bedside
