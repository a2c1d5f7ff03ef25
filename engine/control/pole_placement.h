#pragma once
// Pole-placement design of the shoulder flexion/extension controller (Klauer et al. 2014, section 2.5.2,
// eqs. (8)-(12); Astrom & Wittenmark 1996, Computer-Controlled Systems, ch. 5).
//
// Plant (eq. 7) with delay d, n = max(d, 2):  A(q) = (q^2 + a1 q + a2) q^(n-2),  B(q) = b0 q^(n-d);
// for the paper's d = 6: A = (q^2 + a1 q + a2) q^4, B = b0.
// Controller (eq. 8):  (1 - q) R_bar(q) u = T(q) r - S(q) y, i.e. R = (1 - q) R_bar with integral action.
// Diophantine equation (9):  A_cl = (1 - q) R_bar A + S B, solved as a square Sylvester system with
// deg R_bar = n - 1, deg S = n, deg A_cl = 2n (5, 6 and 12 for d = 6, as in the paper), where (eq. 10)
//   A_cl = A_cl1 A_cl2 q^(2n-4)   (eight poles at the origin for d = 6),
// and the prefilter (eq. 11)  T = A_cl2 q^(n-2) A_cl1(1) / B(1), giving (eq. 12)
//   y / r = T B / A_cl = A_cl1(1) B / (q^(n-2) A_cl1 B(1)).
// The anti-windup observer (section 2.5.2) is A_aw = A_cl2 q^(n-2), the factor T cancels.
// Because the equation is written with (1 - q), not (q - 1), R_bar has leading coefficient -1 and
// R = (1 - q) R_bar is monic.
//
// Rise time -> poles: A_cl1 and A_cl2 are the pole pairs of continuous second-order systems
// s^2 + 2 D w0 s + w0^2 mapped by z = exp(s h). The paper does not say which rise-time definition it
// uses; here t_r is the 10 % -> 90 % rise time of that system's unit step response, computed exactly
// (no rule-of-thumb formula), so w0 = normalisedRiseTime(D) / t_r (about 3.353 / t_r for D = 0.999).
// Astrom & Wittenmark's alternative, 1 / (maximum slope), would give w0 = e / t_r at D = 1, i.e. a 19 %
// lower w0 (slower poles) for the same number.

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/identification/arx_model.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <vector>

namespace reachstim::control {

// Paper section 2.5.2: "t_r,1 = 0.6 s, t_r,2 = 0.5 s and a damping factor D_i = 0.999 for both".
struct PolePlacementSpec {
  double tr1 = 0.6, d1 = 0.999, tr2 = 0.5, d2 = 0.999, sample_period = kSamplePeriod;
};

// Every polynomial: coefficients of q, highest power first.
struct RstDesign {
  Eigen::VectorXd R_bar;  // deg n-1 (5 for d = 6, 6 coefficients), leading coefficient -1
  Eigen::VectorXd S;      // deg n (6)
  Eigen::VectorXd T;      // deg n (6), eq. (11)
  Eigen::VectorXd R;      // (1 - q) R_bar, deg n, monic: the controller's full denominator
  Eigen::VectorXd A_cl;   // deg 2n (12), eq. (10)
  Eigen::VectorXd A_aw;   // anti-windup observer A_cl2 q^(n-2), deg n, monic
  std::vector<std::complex<double>> closed_loop_poles;  // roots of A_cl: A_cl1's, A_cl2's, then the zeros
  // Added for callers that check or plot the design:
  Eigen::VectorXd A, B;          // the plant polynomials used
  Eigen::VectorXd A_cl1, A_cl2;  // the two monic second-order factors (reference / disturbance poles)
};

// w0 * t_r for the 10-90 % rise time t_r of s^2 + 2 D w0 s + w0^2; D > 0 (3.358 at D = 1,
// 1.638 at D = 0.5). Any thread; real-time safe but not cheap (a few thousand evaluations).
double normalisedRiseTime(double damping);

// The discrete pole pair z = exp(s h) of that continuous system with rise time t_r. Any thread;
// real-time safe but not cheap.
std::array<std::complex<double>, 2> discretePolePair(double rise_time, double damping, double sample_period);

// Solves eqs. (9)-(11) for the identified model. Refuses b0 = 0, non-finite numbers, delays outside
// 1..identification::kMaxDelay, non-positive rise times, damping <= 0 and a non-positive sample period.
// Any thread; allocates (set-up procedure, CLI), not for the real-time tick.
Result<RstDesign> designPolePlacement(const identification::ArxModel& model,
                                      const PolePlacementSpec& spec = {});

}  // namespace reachstim::control
