#pragma once
// Electromagnetic joint brakes with switching delays, and the Karnopp stick-slip law that turns
// their holding capacity into joint torques.
//
// Why not MuJoCo frictionloss: soft friction constraints creep under a static load (0.22 rad in
// 10 s at 2.4 Nm against a 2.5 Nm brake, VIRTUAL_PATIENT.md 3.2), and the noslip post-solver that
// fixes it costs 50 iterations per step. Here the stuck joints' torques are solved exactly from the
// step's mass matrix so their velocity is zero after the step; a joint whose required torque exceeds
// the static holding torque slips against the kinetic torque (0.75 of static) until it can stick again.

#include "engine/common/arm.h"

#include <Eigen/Core>

namespace reachstim::sim {

// Coil timing of one brake: after a lock command nothing happens for engage/2, then the holding
// torque rises linearly for engage/2 (INTORQ BFK458-06: t11 15 ms + t12 13 ms, VIRTUAL_PATIENT.md 3.2);
// after a release command the torque holds for 2/3 of the release time, then falls linearly.
class BrakeCoil {
 public:
  // Tick thread; real-time safe.
  void configure(double engage_s, double release_s, bool locked);
  // Tick thread; real-time safe.
  void command(bool lock);
  // Advances by dt; returns the holding fraction in [0, 1]. Tick thread; real-time safe.
  double step(double dt_s);
  // Current holding fraction. Tick thread; real-time safe.
  double fraction() const { return fraction_; }
  // The last command (true = lock). Tick thread; real-time safe.
  bool commandedLock() const { return target_; }

 private:
  double engage_s_ = 0.03, release_s_ = 0.045;
  bool target_ = true;
  double dead_time_s_ = 0.0;
  double fraction_ = 1.0;
};

// Friction of all three joints for one physics step (Karnopp 1985; Pennestri et al. 2016).
class StickSlip {
 public:
  // Forgets which joints stick. Tick thread; real-time safe.
  void reset();
  // Returns the friction torques for this step.
  //   mass:       the matrix the integrator inverts (M + h diag(damping) for MuJoCo's Euler),
  //   other_force: all generalised forces except friction, velocity, position, static capacity (Nm),
  //   kinetic_ratio: kinetic / static. Stuck joints are pulled back to the angle where they stuck.
  // Tick thread; real-time safe (fixed-size Eigen types).
  JointArray solve(const Eigen::Matrix3d& mass, const Eigen::Vector3d& other_force,
                   const Eigen::Vector3d& qvel, const Eigen::Vector3d& qpos,
                   const Eigen::Vector3d& static_capacity, double kinetic_ratio, double step_s);
  // Whether the joint stuck in the last solve. Tick thread; real-time safe.
  bool stuck(Joint j) const { return stuck_[index(j)]; }

 private:
  std::array<bool, kJointCount> stuck_{false, false, false};
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero();
};

}  // namespace reachstim::sim
