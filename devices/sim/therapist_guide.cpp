#include "devices/sim/therapist_guide.h"

#include <algorithm>
#include <cmath>

namespace reachstim::sim {
namespace {

// Gains per joint (elevation, horizontal, elbow) [A]: ~10 rad/s bandwidth on the shoulder's
// ~0.5 kg m^2, torque limits well below what would hurt and above the arm's residual weight.
constexpr JointArray kP{60.0, 30.0, 20.0};
constexpr JointArray kD{8.0, 3.0, 2.0};
constexpr JointArray kI{40.0, 20.0, 15.0};
constexpr JointArray kIntegralLimit{4.0, 2.0, 2.0};
constexpr JointArray kTorqueLimit{15.0, 8.0, 6.0};
constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

void TherapistGuide::start(const JointArray& from, const JointArray& target, double speed_rad_s) {
  active_ = true;
  target_ = target;
  reference_ = from;
  integral_ = {};
  double longest = 1e-9;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    longest = std::max(longest, std::abs(target[j] - from[j]));
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    rate_[j] = std::max(speed_rad_s, 1e-3) * std::abs(target[j] - from[j]) / longest;
  }
}

JointArray TherapistGuide::torque(double dt_s, const JointArray& q, const JointArray& residual_load) {
  JointArray tau{};
  if (!active_) {
    return tau;
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const double remaining = target_[j] - reference_[j];
    const double move = std::clamp(remaining, -rate_[j] * dt_s, rate_[j] * dt_s);
    reference_[j] = std::abs(remaining) <= rate_[j] * dt_s ? target_[j] : reference_[j] + move;
    const double velocity_ref = move / dt_s;
    const double error = reference_[j] - q[j];
    integral_[j] = std::clamp(integral_[j] + kI[j] * error * dt_s, -kIntegralLimit[j], kIntegralLimit[j]);
    // -kD * qdot is applied implicitly (damping()); the reference velocity is fed forward here.
    const double t = kP[j] * error + kD[j] * velocity_ref + integral_[j] - residual_load[j];
    tau[j] = std::clamp(t, -kTorqueLimit[j], kTorqueLimit[j]);
  }
  return tau;
}

JointArray TherapistGuide::damping() const {
  return active_ ? kD : JointArray{};
}

bool TherapistGuide::settled(const JointArray& q, const JointArray& qdot) const {
  if (!active_) {
    return false;
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (reference_[j] != target_[j] || std::abs(q[j] - target_[j]) > 0.3 * kDeg ||
        std::abs(qdot[j]) > 0.5 * kDeg) {
      return false;
    }
  }
  return true;
}

}  // namespace reachstim::sim
