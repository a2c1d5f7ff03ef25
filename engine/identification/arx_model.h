#pragma once
// The shoulder elevation model of Klauer et al. 2014, eq. (7):
//   theta_u(k) = B(q)/A(q) v(k) + q^2/A(q) e(k),  B(q) = b0,  A(q) = (q^2 + a1 q + a2) q^4,
// i.e. the difference equation  y(k) = -a1 y(k-1) - a2 y(k-2) + b0 u(k-d) + noise  with d = 6.
// The delay d is a parameter here so other delays can be tried; the paper observed six samples.

#include <vector>

namespace reachstim::identification {

inline constexpr int kPaperDelay = 6;  // samples (240 ms at 25 Hz), paper section 2.5.2
inline constexpr int kMaxDelay = 50;   // 2 s: anything longer is not a muscle

struct ArxModel {
  double b0 = 0.0;  // rad per uC
  double a1 = 0.0;
  double a2 = 0.0;
  int delay = kPaperDelay;  // samples, >= 1
};

// True when both roots of q^2 + a1 q + a2 lie strictly inside the unit circle (Jury conditions).
// Any thread; real-time safe.
bool isStable(const ArxModel& model);

// Steady-state gain b0 / (1 + a1 + a2), rad per uC (infinite when the model has a pole at 1).
// Any thread; real-time safe.
double staticGain(const ArxModel& model);

// Noise-free response to the input deviations u (uC), one output per input sample. The system starts
// at rest at the operating point: u(k) = 0 for k < 0 and the output deviation is 0, so
// y(k) = y0 + [B/A u](k). Pass deviations from the operating point's charge, and y0 its angle.
// Any thread; allocates (not for the real-time tick).
std::vector<double> simulateArx(const ArxModel& model, const std::vector<double>& u, double y0 = 0.0);

}  // namespace reachstim::identification
