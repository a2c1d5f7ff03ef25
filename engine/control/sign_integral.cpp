#include "engine/control/sign_integral.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace reachstim::control {

SignIntegralLaw::SignIntegralLaw(double slope_uC, double lo_uC, double hi_uC)
    : slope_(std::isfinite(slope_uC) ? std::abs(slope_uC) : 0.0), lo_(lo_uC), hi_(hi_uC) {
  if (lo_ > hi_) {
    std::swap(lo_, hi_);
  }
  reset(0.0);
}

void SignIntegralLaw::reset(double u0) {
  u_ = std::clamp(std::isnan(u0) ? 0.0 : u0, lo_, hi_);
  saturated_ = false;
}

double SignIntegralLaw::step(double error) {
  if (std::isnan(error)) {
    return u_;
  }
  const double sign = error > 0.0 ? 1.0 : (error < 0.0 ? -1.0 : 0.0);
  const double x = u_ + slope_ * sign;
  // eq. (15): the bounds themselves already count as saturated
  saturated_ = x <= lo_ || x >= hi_;
  u_ = std::clamp(x, lo_, hi_);
  return u_;
}

RotationCharges splitRotation(double u_r) {
  if (u_r > 0.0) {
    return {u_r, 0.0};
  }
  if (u_r < 0.0) {
    return {0.0, -u_r};
  }
  return {};  // zero and NaN
}

SignIntegralLaw rotationLaw(double vmax_posterior_uC, double vmax_anterior_uC, double slope_uC) {
  return SignIntegralLaw(slope_uC, -vmax_posterior_uC, vmax_anterior_uC);
}

SignIntegralLaw elbowLaw(double vmax_biceps_uC, double slope_uC, double v_init_uC) {
  SignIntegralLaw law(slope_uC, 0.0, vmax_biceps_uC);
  law.reset(v_init_uC);
  return law;
}

}  // namespace reachstim::control
