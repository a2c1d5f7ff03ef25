#pragma once
// The integral laws with constant slope of Klauer et al. 2014, sections 2.5.4 and 2.5.5:
//   u(k+1) = sat_{lo,hi}(u(k) + c sgn(e(k)))                      (eqs. 15 and 16, e = r - y)
// with sat_{b1,b2}(x) = b1 for x <= b1, x inside, b2 for x >= b2 (eq. 15); the saturation inside the
// integrator is the law's anti-windup. Shoulder horizontal rotation (2.5.4): one virtual actuation u_r in
// [-vmax_posterior, vmax_anterior], u_r(0) = 0, c_r = 0.3 uC per sample, split onto the two deltoid
// heads by eqs. (13)-(14). Elbow (2.5.5): the biceps charge in [0, vmax_biceps] from v_b,init.

namespace reachstim::control {

// Paper 2.5.4: "the positive gain c_r is set to 0.3 uAs" (printed "0.3 u as"), per 40 ms sample.
inline constexpr double kPaperRotationSlope_uC = 0.3;
// Paper 2.5.5 prints c_e = 6.7 nAs = 0.0067 uC per sample. At 25 Hz that ramps a biceps through a
// typical 10-20 uC range in 60-120 s, far slower than the movements the paper reports, so the printed
// unit is probably wrong; the controller engineer chooses the value used (this is only the printed one).
inline constexpr double kPaperElbowSlopePrinted_uC = 0.0067;

class SignIntegralLaw {
 public:
  // slope c >= 0 per sample (a negative slope is taken as its magnitude), bounds lo <= hi (swapped
  // if given the other way round). Any thread; real-time safe.
  SignIntegralLaw(double slope_uC, double lo_uC, double hi_uC);

  // u(0) = u0, clamped into [lo, hi]; NaN counts as 0 clamped. Control thread; real-time safe.
  void reset(double u0);
  // One sample: u(k+1) = sat(u(k) + c sgn(error)); sgn(0) = 0; a NaN error holds u.
  // Control thread; real-time safe.
  double step(double error);
  // True when the last step's u(k) + c sgn(e) reached or passed a bound (eq. 15 returns the bound).
  // Real-time safe.
  bool saturated() const { return saturated_; }
  double output() const { return u_; }
  double slope() const { return slope_; }
  double lower() const { return lo_; }
  double upper() const { return hi_; }

 private:
  double slope_, lo_, hi_;
  double u_ = 0.0;
  bool saturated_ = false;
};

struct RotationCharges {
  double anterior = 0.0;   // uC, v_d,a: positive phi_u (inward rotation)
  double posterior = 0.0;  // uC, v_d,p: negative phi_u (outward rotation)
};

// Eqs. (13)-(14): u_r > 0 drives the anterior head, u_r < 0 the posterior head, the other gets 0.
// NaN gives no stimulation. Any thread; real-time safe.
RotationCharges splitRotation(double u_r);

// The horizontal-rotation law of 2.5.4, bounds [-vmax_posterior, vmax_anterior], reset to u_r(0) = 0.
// Any thread; real-time safe.
SignIntegralLaw rotationLaw(double vmax_posterior_uC, double vmax_anterior_uC,
                            double slope_uC = kPaperRotationSlope_uC);

// The elbow law of 2.5.5 (eq. 16), bounds [0, vmax_biceps], reset to v_init (clamped). The slope is the
// caller's choice; kPaperElbowSlopePrinted_uC is the printed value. Any thread; real-time safe.
SignIntegralLaw elbowLaw(double vmax_biceps_uC, double slope_uC, double v_init_uC = 0.0);

}  // namespace reachstim::control
