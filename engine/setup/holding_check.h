#pragma once
// Whether the locked brakes hold the arm where the therapist let go of it (docs/SAFETY.md "The arm never
// falls": the set-up keeps the arm inside the poses its brakes can hold, and says so when one cannot be
// held). Started the tick the hands let go, with every brake locked and nothing stimulated; it watches the
// encoders for watch_s. A joint that moves more than slide_limit_rad from where it was let go is sliding
// through its brake: the pose cannot be held, and the set-up must take the arm back and say so, before the
// slide becomes a drop (the supervisor stops only at 10 deg, SafetyLimits::max_locked_slip_rad). The
// teach-in of the wizard (TeachActivity) and of the headless set-up run it over the second they average;
// the step response (StepResponseProcedure) watches its two locked joints with it while the shoulder moves.
//
// States: Idle -> Watching -> Held | Slid. start() and step() are tick-thread, real-time safe;
// cannotHoldMessage() allocates.

#include "engine/common/tick_io.h"

#include <string>

namespace reachstim::setup {

struct HoldingCheckConfig {
  double watch_s = 1.0;  // the teach-in's averaging second: the check adds no time to the set-up
  // 2 deg: above what a held arm settles in the shells once the hands let go (teach-in: at most 0.9 deg on
  // S1-S5, 1.2 deg on the 1000 random subjects of `soak --seed 1`), well below the 5 deg a stop may move
  // the arm (docs/SAFETY.md).
  double slide_limit_rad = 2.0 * M_PI / 180.0;
};

class HoldingCheck {
 public:
  enum class State { Idle, Watching, Held, Slid };

  explicit HoldingCheck(const HoldingCheckConfig& config = {}) : config_(config) {}

  // The hands have just let go: the next valid reading is where the arm was left. Only the `watched` joints
  // count (those whose brake is locked).
  void start(const BrakeArray& watched = {true, true, true});
  // One tick with every brake locked; invalid readings are skipped (they do not count as time held).
  State step(const SensorFrame& frame);

  State state() const { return state_; }
  // The joint that moved most from where it was let go, and how far (rad), so far.
  Joint slidJoint() const { return slidJoint_; }
  double slid_rad() const { return slid_rad_; }

 private:
  HoldingCheckConfig config_;
  State state_ = State::Idle;
  bool anchored_ = false;
  BrakeArray watched_{true, true, true};
  JointArray letGo_{};
  int heldTicks_ = 0;
  Joint slidJoint_ = Joint::ShoulderElevation;
  double slid_rad_ = 0.0;
};

// What the therapist reads when the brakes cannot hold the arm `where` ("at the mouth pose", "while the
// shoulder steps"): which joint slid how far through its locked brake. Any thread; allocates.
std::string cannotHoldMessage(const std::string& where, Joint joint, double slid_rad);
// The teach-in's: cannotHoldMessage() at the `pose` ("mouth", "rest") and what to do (the wizard's page and
// the headless set-up's error). Any thread; allocates.
std::string teachCannotHoldMessage(const std::string& pose, Joint joint, double slid_rad);

}  // namespace reachstim::setup
