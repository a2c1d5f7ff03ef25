#pragma once
// One stimulated muscle as a Hammerstein chain (VIRTUAL_PATIENT.md section 4):
//   charge -> recruitment (smooth clamp between threshold and saturation)
//          -> pure delay (stimulator latency + electromechanical delay)
//          -> two first-order activation lags
//          -> fitness (Riener/Veltink fatigue and recovery)
//          -> torque = T_max * fitness * activation * f_theta(angle) * f_omega(velocity).
// Fixed-size state, no allocation: step() runs inside the physics loop.

#include "devices/sim/subject.h"

#include <array>

namespace reachstim::sim {

// Smooth clamp S(x) = 3x^2 - 2x^3 on [0, 1], 0 below, 1 above (VIRTUAL_PATIENT.md section 4 step 2).
double recruitmentCurve(double x);

class MuscleChannel {
 public:
  // Tick thread (construction time); not real-time safe only in the sense that it is called once.
  void configure(const MuscleParams& params, double total_delay_s, double tau1_s, double tau2_s,
                 double step_s);
  // Schedules a new charge (uC, already clamped by the stimulator) that takes effect after the delay.
  // Tick thread; real-time safe.
  void command(double now_s, double charge_uC);
  // Advances the chain by one physics step ending at now_s. Tick thread; real-time safe.
  void step(double now_s, double angle_rad, double velocity_rad_s);
  // Zeroes activation and fitness history (fresh muscle). Tick thread; real-time safe.
  void reset();

  // The muscle torque (Nm) after the last step; multiply by params().coupling for joint torques.
  // Tick thread; real-time safe.
  double torque() const { return torque_; }
  // Fitness mu in [mu_min, 1]. Tick thread; real-time safe.
  double fitness() const { return fitness_; }
  // Output of the second activation lag in [0, 1]. Tick thread; real-time safe.
  double activation() const { return act2_; }
  // The delayed recruitment now driving the lags. Tick thread; real-time safe.
  double recruitment() const { return recruitment_; }
  // Any thread that owns the channel; real-time safe.
  const MuscleParams& params() const { return params_; }

 private:
  struct Pending {
    double effective_s;
    double recruitment;
  };
  static constexpr int kQueue = 32;

  MuscleParams params_{};
  double delay_s_ = 0.1;
  double alpha1_ = 0.0, alpha2_ = 0.0;  // exact first-order discretisation per step
  double step_s_ = 0.004;
  std::array<Pending, kQueue> queue_{};
  int head_ = 0, size_ = 0;
  double recruitment_ = 0.0, act1_ = 0.0, act2_ = 0.0, fitness_ = 1.0, torque_ = 0.0;
};

}  // namespace reachstim::sim
