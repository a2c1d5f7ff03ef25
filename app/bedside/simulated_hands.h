#pragma once
// The therapist's hands on the virtual patient, as the set-up wizard's "move the arm there" button uses
// them: guide the arm to a pose at a human pace with the brakes released, then either keep holding it
// (a calibration pose the brakes could not hold resting records while the therapist holds still) or let
// the brakes lock and let go (thresholds, the 12 poses, step response, teach-in), as
// HeadlessBedside::placeArm() does headless. Without the
// capability (hardware: the therapist's own hands) every request is ignored and the state stays Off.
//
// States: Off -> Guiding -> Holding (hold) | Locking (0.2 s, brakes locked, hands still on) -> Off.
// Tick thread only; real-time safe.

#include "devices/interfaces/arm_guide.h"
#include "engine/common/tick_io.h"

#include <cstdint>

namespace reachstim::bedside {

enum class HandsState : std::uint8_t { Off, Guiding, Holding, Locking };

class SimulatedHands {
 public:
  static constexpr double kSpeed_rad_s = 0.6;  // a therapist moves the arm at roughly this pace
  static constexpr double kLockSeconds = 0.2;  // brakes engage while the hands still hold the arm
  static constexpr double kTimeout_s = 20.0;   // give up guiding after this long

  explicit SimulatedHands(ArmGuide* guide) : guide_(guide) {}

  // Tick thread. Starts guiding to `pose`; `letGo` = lock the brakes and release once there.
  void place(const JointArray& pose, bool letGo, double now_s);
  // Tick thread. Locks the brakes, then lets go (the end of the 12-pose calibration).
  void lockAndLetGo(double now_s);
  // Tick thread. Advances the state; `command` is overridden while the hands decide the brakes (Guiding:
  // all released, nothing stimulated; Locking: all locked, nothing stimulated). Returns true then.
  bool step(double now_s, ActuatorCommand& command);

  HandsState state() const { return state_; }
  // Whether the last guidance ended without reaching the pose.
  bool timedOut() const { return timedOut_; }

 private:
  ArmGuide* guide_;  // null: no simulated hands
  HandsState state_ = HandsState::Off;
  bool letGo_ = true;
  bool timedOut_ = false;
  double since_s_ = 0.0;
};

}  // namespace reachstim::bedside
