#include "devices/sim/brake.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace reachstim::sim {
namespace {

constexpr double kAnchorTime_s = 0.05;  // how fast a stuck joint is pulled back onto its anchor
constexpr double kRestSpeed = 1e-4;     // rad/s: a joint this slow may stick from rest

double signOf(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

void BrakeCoil::configure(double engage_s, double release_s, bool locked) {
  engage_s_ = engage_s;
  release_s_ = release_s;
  target_ = locked;
  fraction_ = locked ? 1.0 : 0.0;
  dead_time_s_ = 0.0;
}

void BrakeCoil::command(bool lock) {
  if (lock == target_) {
    return;
  }
  target_ = lock;
  dead_time_s_ = lock ? 0.5 * engage_s_ : (2.0 / 3.0) * release_s_;
}

double BrakeCoil::step(double dt_s) {
  if (dead_time_s_ > 0.0) {
    dead_time_s_ -= dt_s;
    return fraction_;
  }
  const double ramp_s = target_ ? 0.5 * engage_s_ : release_s_ / 3.0;
  const double delta = dt_s / ramp_s;
  fraction_ = target_ ? std::min(1.0, fraction_ + delta) : std::max(0.0, fraction_ - delta);
  return fraction_;
}

void StickSlip::reset() {
  stuck_ = {false, false, false};
  anchor_.setZero();
}

JointArray StickSlip::solve(const Eigen::Matrix3d& mass, const Eigen::Vector3d& other_force,
                            const Eigen::Vector3d& qvel, const Eigen::Vector3d& qpos,
                            const Eigen::Vector3d& static_capacity, double kinetic_ratio, double step_s) {
  const Eigen::Matrix3d w = mass.inverse();  // 3x3 closed form
  const Eigen::Vector3d v_free = qvel + step_s * (w * other_force);
  const Eigen::Vector3d kinetic = kinetic_ratio * static_capacity;

  // Candidates for sticking: joints stuck before, joints at rest, and slipping joints whose kinetic
  // friction alone would stop them within this step.
  std::array<bool, kJointCount> candidate{};
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (static_capacity[i] <= 0.0) {
      continue;
    }
    const double slip_torque = -kinetic[i] * signOf(qvel[i]);
    const double v_with_slip = v_free[i] + step_s * w(i, i) * slip_torque;
    candidate[i] = stuck_[i] || std::abs(qvel[i]) < kRestSpeed || signOf(v_with_slip) != signOf(qvel[i]);
    if (!candidate[i]) {
      torque[i] = slip_torque;
    }
    if (candidate[i] && !stuck_[i]) {
      anchor_[i] = qpos[i];
    }
  }

  for (int iteration = 0; iteration < 4; ++iteration) {
    // Solve W_cc tau_c = (v_target_c - v_free_c) / h - (W tau_nc)_c with the other rows fixed.
    Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    Eigen::Vector3d fixed = torque;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (candidate[i]) {
        fixed[i] = 0.0;
      }
    }
    const Eigen::Vector3d coupled = w * fixed;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!candidate[i]) {
        continue;
      }
      const double v_target = -(qpos[i] - anchor_[i]) / kAnchorTime_s;
      rhs[i] = (v_target - v_free[i]) / step_s - coupled[i];
      for (std::size_t j = 0; j < kJointCount; ++j) {
        a(i, j) = candidate[j] ? w(i, j) : (i == j ? 1.0 : 0.0);
      }
    }
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (!candidate[j]) {
        for (std::size_t i = 0; i < kJointCount; ++i) {
          a(i, j) = i == j ? 1.0 : 0.0;
        }
      }
    }
    const Eigen::Vector3d solved = a.inverse() * rhs;

    // The candidate that most exceeds its limit breaks free (static if it was stuck, else kinetic).
    int worst = -1;
    double worst_ratio = 1.0;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!candidate[i]) {
        continue;
      }
      torque[i] = solved[i];
      const bool from_rest = stuck_[i] || std::abs(qvel[i]) < kRestSpeed;
      const double limit = from_rest ? static_capacity[i] : kinetic[i];
      const double ratio = std::abs(solved[i]) / std::max(limit, 1e-12);
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0) {
      break;
    }
    candidate[worst] = false;
    torque[worst] = kinetic[worst] * signOf(solved[worst]);
  }

  JointArray out{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    stuck_[i] = candidate[i];
    out[i] = torque[i];
  }
  return out;
}

}  // namespace reachstim::sim
