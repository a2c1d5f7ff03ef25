#include "devices/sim/muscle_channel.h"

#include <algorithm>
#include <cmath>

namespace reachstim::sim {
namespace {

// Hill-type force-velocity factor with Af = 0.3 (OpenSim Thelen2003 "Af", VIRTUAL_PATIENT.md 1.3) and
// a maximum shortening speed of 8 rad/s at the joint [A]; lengthening saturates at 1.3 [A].
double forceVelocity(double shortening_rad_s) {
  constexpr double kMaxSpeed = 8.0, kAf = 0.3;
  if (shortening_rad_s >= 0.0) {
    const double v = std::min(shortening_rad_s / kMaxSpeed, 1.0);
    return (1.0 - v) / (1.0 + v / kAf);
  }
  const double v = -shortening_rad_s;
  return 1.0 + 0.3 * v / (v + 0.1 * kMaxSpeed);
}

}  // namespace

double recruitmentCurve(double x) {
  if (x <= 0.0) {
    return 0.0;
  }
  if (x >= 1.0) {
    return 1.0;
  }
  return x * x * (3.0 - 2.0 * x);
}

void MuscleChannel::configure(const MuscleParams& params, double total_delay_s, double tau1_s, double tau2_s,
                              double step_s) {
  params_ = params;
  delay_s_ = total_delay_s;
  step_s_ = step_s;
  alpha1_ = 1.0 - std::exp(-step_s / tau1_s);
  alpha2_ = 1.0 - std::exp(-step_s / tau2_s);
  reset();
}

void MuscleChannel::reset() {
  head_ = size_ = 0;
  recruitment_ = act1_ = act2_ = torque_ = 0.0;
  fitness_ = 1.0;
}

void MuscleChannel::command(double now_s, double charge_uC) {
  const double span = params_.recruitment_saturation_uC - params_.recruitment_threshold_uC;
  const double r = recruitmentCurve((charge_uC - params_.recruitment_threshold_uC) / span);
  const Pending p{now_s + delay_s_, r};
  if (size_ == kQueue) {
    // Commands faster than the delay drains them: the newest replaces the last pending one.
    queue_[(head_ + size_ - 1) % kQueue] = p;
    return;
  }
  queue_[(head_ + size_) % kQueue] = p;
  ++size_;
}

void MuscleChannel::step(double now_s, double angle_rad, double velocity_rad_s) {
  // Half a step of tolerance so a delay that is a whole number of steps lands on that step.
  while (size_ > 0 && queue_[head_].effective_s <= now_s + 0.5 * step_s_) {
    recruitment_ = queue_[head_].recruitment;
    head_ = (head_ + 1) % kQueue;
    --size_;
  }
  act1_ += alpha1_ * (recruitment_ - act1_);
  act2_ += alpha2_ * (act1_ - act2_);

  // Riener & Veltink 1998 fitness, as coded in cocofest (VIRTUAL_PATIENT.md 1.4):
  //   dmu/dt = (mu_min - mu) a / T_fat + (1 - mu)(1 - a) / T_rec
  const double a = act2_;
  fitness_ += step_s_ * ((params_.fitness_min - fitness_) * a / params_.fatigue_time_s +
                         (1.0 - fitness_) * (1.0 - a) / params_.recovery_time_s);

  const double x = (angle_rad - params_.optimum_angle_rad) / params_.angle_width_rad;
  const double f_theta = std::exp(-x * x);
  // The muscle shortens when its main joint moves in the direction the muscle drives it.
  const double direction = params_.coupling[index(params_.length_joint)] >= 0.0 ? 1.0 : -1.0;
  torque_ = params_.max_torque_Nm * fitness_ * a * f_theta * forceVelocity(direction * velocity_rad_s);
}

}  // namespace reachstim::sim
