#include "engine/control/rst_controller.h"

#include <algorithm>
#include <cmath>

namespace reachstim::control {

namespace {

// Right-aligned copy of a coefficient vector (highest power first) into `size` entries, normalised by
// `lead`: index i is then the coefficient of q^-i after dividing the law by q^(size-1).
std::vector<double> aligned(const Eigen::VectorXd& p, Eigen::Index size, double lead) {
  std::vector<double> out(static_cast<size_t>(size), 0.0);
  const Eigen::Index offset = size - p.size();
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    out[static_cast<size_t>(offset + i)] = p[i] / lead;
  }
  return out;
}

// Newest value to index 0, everything else one place older. No allocation.
void push(std::vector<double>& history, double value) {
  std::copy_backward(history.begin(), history.end() - 1, history.end());
  history[0] = value;
}

}  // namespace

Result<bool> RstController::configure(const RstDesign& design, double u_min, double u_max, AntiWindup mode) {
  const Eigen::Index size = design.R.size();
  if (size < 2 || design.A_aw.size() != size || design.S.size() == 0 || design.S.size() > size ||
      design.T.size() == 0 || design.T.size() > size) {
    return Error{"controller polynomials are inconsistent: need deg S, deg T <= deg R = deg A_aw >= 1"};
  }
  if (!design.R.allFinite() || !design.S.allFinite() || !design.T.allFinite() || !design.A_aw.allFinite() ||
      design.R[0] == 0.0 || design.A_aw[0] == 0.0) {
    return Error{"controller polynomials must be finite with non-zero leading coefficients"};
  }
  if (!std::isfinite(u_min) || !std::isfinite(u_max) || !(u_min < u_max)) {
    return Error{"charge limits need u_min < u_max"};
  }
  const double lead = design.R[0];  // R u = T r - S y scaled so that R is monic
  r_coef_ = aligned(design.R, size, lead);
  s_coef_ = aligned(design.S, size, lead);
  t_coef_ = aligned(design.T, size, lead);
  // Without anti-windup the observer is R itself: v then follows R v = T r - S y, blind to saturation.
  aw_coef_ = mode == AntiWindup::Observer ? aligned(design.A_aw, size, design.A_aw[0]) : r_coef_;
  const auto n = static_cast<size_t>(size);
  ref_.assign(n, 0.0);
  meas_.assign(n, 0.0);
  u_.assign(n - 1, 0.0);
  v_.assign(n - 1, 0.0);
  u_min_ = u_min;
  u_max_ = u_max;
  reset(std::clamp(0.0, u_min, u_max), 0.0, 0.0);
  return true;
}

void RstController::reset(double u_init, double y_now, double r_now) {
  if (!configured()) {
    return;
  }
  const double u0 = std::isfinite(u_init) ? std::clamp(u_init, u_min_, u_max_) : u_min_;
  std::fill(ref_.begin(), ref_.end(), std::isfinite(r_now) ? r_now : 0.0);
  std::fill(meas_.begin(), meas_.end(), std::isfinite(y_now) ? y_now : 0.0);
  std::fill(u_.begin(), u_.end(), u0);
  std::fill(v_.begin(), v_.end(), u0);
  saturated_ = false;
}

double RstController::step(double reference, double measured) {
  if (!configured()) {
    return 0.0;
  }
  if (!std::isfinite(reference) || !std::isfinite(measured)) {
    return u_[0];
  }
  push(ref_, reference);
  push(meas_, measured);
  double v = 0.0;
  for (size_t i = 0; i < ref_.size(); ++i) {
    v += t_coef_[i] * ref_[i] - s_coef_[i] * meas_[i];
  }
  for (size_t i = 1; i < ref_.size(); ++i) {
    v += (aw_coef_[i] - r_coef_[i]) * u_[i - 1] - aw_coef_[i] * v_[i - 1];
  }
  const double u = std::clamp(v, u_min_, u_max_);
  saturated_ = v < u_min_ || v > u_max_;
  push(u_, u);
  push(v_, v);
  return u;
}

void RstController::setLimits(double u_min, double u_max) {
  if (std::isfinite(u_min) && std::isfinite(u_max) && u_min < u_max) {
    u_min_ = u_min;
    u_max_ = u_max;
  }
}

}  // namespace reachstim::control
