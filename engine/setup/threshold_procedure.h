#pragma once
// Stimulation thresholds (paper section 2.3): for each muscle in turn the charge ramps up slowly while
// the therapist watches; "motion visible" records the onset of a visible contraction (required for the
// medial deltoid, whose controller works between onset and maximum, 2.5.2) and "maximum tolerated"
// records the upper bound and ends the muscle. Stop zeroes the charge at any moment.
//
// States: Idle -> Ramping(muscle) -> Idle (muscle done) ... ; Stopped after stop() until the next start.
// The brake of the joint the muscle moves is released while ramping so the motion can be seen; the
// other two stay locked. Once that joint has moved hold_after_rad from where the ramp began, or has come
// within range_margin_rad of its range, the contraction has been seen: its brake locks again and holds the
// joint while the ramp goes on to the maximum tolerated charge, so the ramp never throws the free arm into a
// pose the brakes cannot hold (docs/SAFETY.md "The arm never falls"). If the muscle then pushes the locked
// joint slip_limit_rad through its brake, the ramp ends there: that charge becomes the muscle's maximum and
// brakeLimited() says so (a muscle stronger than its brake; the therapist is told, paper 2.2 brakes).
// Tick thread only; real-time safe.

#include "engine/common/stimulation_calibration.h"
#include "engine/common/tick_io.h"
#include "engine/kinematics/joint_limits.h"

namespace reachstim::setup {

struct ThresholdConfig {
  double ramp_uC_per_s = 1.0;              // slow enough to see the onset within one 0.04 uC step
  double search_limit_uC = 40.0;           // the ramp never passes this (well below the 63.5 uC device limit)
  double hold_after_rad = 15.0 * kDegree;  // motion that shows the contraction beyond doubt
  double range_margin_rad = 5.0 * kDegree;  // lock before the joint runs into its range's end
  double slip_limit_rad = 1.5 * kDegree;    // a locked joint moving this far slips (as MotionConfig)
  JointLimits range{};                      // the exoskeleton's joint ranges
};

// The joint each muscle moves (paper Table 1).
Joint jointOf(Muscle m);

class ThresholdProcedure {
 public:
  enum class State { Idle, Ramping, Stopped };

  explicit ThresholdProcedure(ThresholdConfig config = {}) : config_(config) {}

  void start(Muscle m);     // therapist: the arm is placed, ramp this muscle from zero
  void motionVisible();     // therapist: onset seen at the current charge
  void maximumTolerated();  // the user's limit: the current charge is the maximum; the muscle is done
  void stop();              // at once: zero charge

  ActuatorCommand step(const SensorFrame& frame);

  State state() const { return state_; }
  // While Ramping: the joint has moved far enough and its brake holds it (the ramp goes on).
  bool holding() const { return holding_; }
  Muscle muscle() const { return muscle_; }
  double charge() const { return charge_; }
  bool thresholdFound(Muscle m) const { return thresholdFound_[index(m)]; }
  bool maximumFound(Muscle m) const { return maximumFound_[index(m)]; }
  // The maximum was set where the muscle began to slip its locked joint's brake, below the tolerated charge.
  bool brakeLimited(Muscle m) const { return brakeLimited_[index(m)]; }
  // Every maximum found, and the medial deltoid's onset: the set-up can continue.
  bool complete() const;
  const StimulationCalibration& result() const { return result_; }

 private:
  ThresholdConfig config_;
  State state_ = State::Idle;
  Muscle muscle_ = Muscle::Biceps;
  double charge_ = 0.0;
  bool started_ = false;  // the ramp's first step has taken the start angle
  bool holding_ = false;
  double startAngle_ = 0.0;
  double lockAngle_ = 0.0;
  int ticksHolding_ = 0;
  std::array<bool, kMuscleCount> brakeLimited_{};
  StimulationCalibration result_{};
  std::array<bool, kMuscleCount> thresholdFound_{};
  std::array<bool, kMuscleCount> maximumFound_{};
};

}  // namespace reachstim::setup
