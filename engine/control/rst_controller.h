#pragma once
// The polynomial controller of eq. (8), R u = T r - S y with R = (1 - q) R_bar, run sample by sample
// with the standard anti-windup scheme for polynomial controllers of Astrom & Wittenmark (1996,
// Computer-Controlled Systems, 3rd ed., on integrator windup) named in Klauer et al. 2014, section 2.5.2:
//   A_aw v = T r - S y + (A_aw - R) u,   u = sat(v) in [u_min, u_max],
// which is the unconstrained law whenever u = v and keeps the controller state consistent with the
// applied (saturated) u otherwise. In backward form (all polynomials of degree n, divided by q^n):
//   v(k) = sum_i t_i r(k-i) - s_i y(k-i) + sum_{i>=1} (aw_i - r_i) u(k-i) - aw_i v(k-i).
// The paper subtracts the angle at activation from measurement and reference (section 2.5.2); that is
// the caller's job (engine/motion), this class just runs the law on the numbers it is given.

#include "engine/common/result.h"
#include "engine/control/pole_placement.h"

#include <vector>

namespace reachstim::control {

class RstController {
 public:
  // Observer: the paper's scheme. None: the same law with no knowledge of the saturation (classic
  // integrator windup); it exists only so tests can show what the anti-windup buys.
  enum class AntiWindup { Observer, None };

  // Takes the design's R, S, T, A_aw (deg S, deg T <= deg R = deg A_aw) and the charge limits.
  // Refuses inconsistent polynomials and u_min >= u_max (keeping any previous configuration). Until
  // configured, step() returns 0.
  // Control or set-up thread, before the loop uses it; allocates.
  Result<bool> configure(const RstDesign& design, double u_min, double u_max,
                         AntiWindup mode = AntiWindup::Observer);

  // Fills the past with a steady state: inputs u_init (clamped to the limits), output y_now, reference
  // r_now. The next outputs are exactly u_init as long as r = y (T(1) = S(1) by design, and the
  // integrator R(1) = 0 holds everything else): the paper's "controller initialization to apply a given
  // constant initial stimulation intensity". Control thread; real-time safe.
  void reset(double u_init, double y_now, double r_now);

  // One 40 ms sample: the charge to apply now. A non-finite reference or measurement holds the last
  // output and leaves the state untouched. Control thread; real-time safe (no allocation).
  double step(double reference, double measured);

  // New charge limits for the following samples (e.g. a recalibrated maximum); ignored unless
  // finite with u_min < u_max. Control thread; real-time safe.
  void setLimits(double u_min, double u_max);

  // True when the last step's unconstrained v lay outside [u_min, u_max]. Any thread that owns the
  // controller; real-time safe.
  bool saturated() const { return saturated_; }
  // The last charge returned (u_init after reset). Real-time safe.
  double output() const { return u_.empty() ? 0.0 : u_[0]; }
  bool configured() const { return !r_coef_.empty(); }

 private:
  // Coefficients normalised so R and A_aw are monic; index i multiplies the signal at k - i.
  std::vector<double> r_coef_, s_coef_, t_coef_, aw_coef_;
  // Histories, index 0 = newest: ref_/meas_ hold k, k-1, ...; u_/v_ hold k-1, k-2, ... before a step.
  std::vector<double> ref_, meas_, u_, v_;
  double u_min_ = 0.0, u_max_ = 0.0;
  bool saturated_ = false;
};

}  // namespace reachstim::control
