#pragma once
// The control law of one joint during one activation j (paper 2.5.2, 2.5.4, 2.5.5). JointActivation
// runs the phases and deactivation rules that all three joints share; a JointLaw supplies what differs:
// the ramp-up before brake release, the per-sample law, and which muscles the control signal drives.
// All methods: tick thread only; real-time safe (no allocation) except where noted.

#include "engine/common/arm.h"

namespace reachstim::motion {

class JointLaw {
 public:
  virtual ~JointLaw() = default;

  // Control signal the ramp-up ends at, reached while the brake is still locked.
  virtual double rampTarget() const = 0;
  // Ramp-up length in seconds; 0 = release the brake at once.
  virtual double rampDuration() const = 0;
  // The brake is being released now: measured angle y0, target angle r.
  virtual void activate(double y0, double target) = 0;
  // One active sample with the measured angle and its velocity (rad/s, over the last 120 ms; 0 for the
  // first samples); returns the control signal.
  virtual double step(double measured, double velocity) = 0;
  // The reference the law is tracking at the current sample (for telemetry and the error rule).
  virtual double reference() const = 0;
  // True once the reference equals the target (the error rule applies from then on).
  virtual bool referenceSettled() const = 0;
  // True while the control signal sits at a bound.
  virtual bool saturated() const = 0;
  // Writes the muscle charges for control signal u (only this joint's muscles; others untouched).
  virtual void applyCharges(double u, MuscleArray& charges) const = 0;
  // The activation ended: remember what the next activation starts from.
  virtual void finish(double lastSignal) = 0;

  // Beyond the paper (movement_learning.h): whether the law's start can be learned, the start its own
  // rule gives, and the range its signal is kept in (the calibrated limits).
  virtual bool learnable() const { return false; }
  virtual double ownStart() const { return rampTarget(); }
  virtual double lowerBound() const { return 0.0; }
  virtual double upperBound() const { return 0.0; }
  // The next activation ramps to `uC` (clamped into the bounds) with the brake locked and starts its law
  // there, instead of its own rule; NaN restores the rule. Used for one activation: finish() clears it.
  virtual void setLearnedStart(double) {}
};

}  // namespace reachstim::motion
