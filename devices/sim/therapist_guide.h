#pragma once
// The therapist's hands during set-up (paper 2.4.1: "the arm and the attached unlocked exoskeleton
// are manually placed by a third person"): a rate-limited reference from the current pose to the
// target at a human pace, followed by a PID with the arm's residual weight as feed-forward, torque
// limited like a gentle pair of hands. The damping part is applied implicitly by the integrator.

#include "engine/common/arm.h"

namespace reachstim::sim {

class TherapistGuide {
 public:
  // Starts moving from `from` to `target`; the joint with the longest way moves at speed_rad_s and
  // the others are scaled to arrive together. Tick thread; real-time safe.
  void start(const JointArray& from, const JointArray& target, double speed_rad_s);
  // Hands off. Tick thread; real-time safe.
  void release() { active_ = false; }
  // Whether the hands are on the arm. Tick thread; real-time safe.
  bool active() const { return active_; }

  // Guidance torque for one step of dt at angles q; `residual_load` is the arm's net static torque
  // (gravity minus springs) the hands carry. Tick thread; real-time safe.
  JointArray torque(double dt_s, const JointArray& q, const JointArray& residual_load);
  // Damping (Nm s/rad) the hands add; zero when released. Tick thread; real-time safe.
  JointArray damping() const;
  // Reference arrived and the arm is within 0.3 deg of the target, slower than 0.5 deg/s.
  // Tick thread; real-time safe.
  bool settled(const JointArray& q, const JointArray& qdot) const;

 private:
  bool active_ = false;
  JointArray target_{}, reference_{}, rate_{}, integral_{};
};

}  // namespace reachstim::sim
