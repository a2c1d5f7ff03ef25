#pragma once
// Identification of the eq. (7) ARX model from a recorded step response (Klauer et al. 2014, section
// 2.5.2: the medial deltoid charge steps from v_low + 0.2 (v_high - v_low) to v_low + 0.8 (v_high - v_low);
// the set-up steps to 0.7, engine/setup/step_response_procedure.h).
//
// Offsets: the recording sits at an operating point (charge ~ 20 % level, arm at some angle), so the
// regression includes a constant term, y(k) = -a1 y(k-1) - a2 y(k-2) + b0 u(k-d) + c. This makes a1, a2,
// b0 independent of any offset in the data and needs no assumption about which samples are at rest.
// The constant is not part of the model the controller uses: the controller works on deviations from
// the angle at activation (paper 2.5.2), so only b0, a1, a2 and d matter there.
//
// Method (Ljung 1999, System Identification, 2nd ed., section 7.6, instrumental-variable methods;
// Young 2011, Recursive Estimation and Time-Series Analysis, 2nd ed., refined IV):
//  1. least squares (LS); biased when the equation error is coloured, which it is whenever the noise is
//     not exactly the q^2/A(q) e of eq. (7), e.g. encoder noise or slow drift on the output;
//  2. instrumental variables with instruments [-x(k-1), -x(k-2), u(k-d), 1], x the noise-free simulated
//     output of the LS model (uncorrelated with the noise, correlated with the regressors);
//  3. six refined passes (Young's simplified refined IV, "SRIV"): instruments simulated from the latest
//     estimate A, data and instruments prefiltered by 1/A(q). This is the optimal IV for white output
//     noise and, on simulated single steps with coloured output noise, was both more accurate and far
//     less often unstable than basic IV or IV4's AR-noise prefilter. An estimate that comes out
//     unstable on the way is mirrored into the unit circle before it makes the next instruments; only
//     the final model must be stable.
//
// The fit is the SIMULATION fit 100 (1 - ||y - y_sim|| / ||y - mean(y)||), y_sim the model's noise-free
// response started at rest at the recording's first charge (see ArxFit offsets). Recordings should
// therefore start with the arm settled at the initial charge, as the paper's step does.

#include "engine/common/result.h"
#include "engine/identification/arx_model.h"

#include <vector>

namespace reachstim::identification {

struct ArxFit {
  ArxModel model;
  double fit_percent = 0.0;  // simulation fit, 100 = perfect, can be negative
  // Operating point: simulateArx(model, u - input_offset_uC, output_offset_rad) is the simulated
  // output behind fit_percent (input_offset_uC = u(0), output_offset_rad = the model's rest angle there).
  double input_offset_uC = 0.0;
  double output_offset_rad = 0.0;
};

// Fewest samples accepted for a given delay: 3 (d + 2) + 20 (44 for the paper's d = 6, 1.8 s at 25 Hz).
// Any thread; real-time safe.
int minimumSamples(int delay);

// Instrumental-variable identification (the paper's method). input_uC: charge per 40 ms sample;
// output_rad: the angle at the same samples. Refuses mismatched lengths, too few samples, NaN/inf,
// a constant input, a constant output, ill-conditioned data and an unstable result.
// Any thread; allocates (set-up procedures, CLI), not for the real-time tick.
Result<ArxFit> identifyArxIv(const std::vector<double>& input_uC, const std::vector<double>& output_rad,
                             int delay = kPaperDelay);

// Plain least squares, the IV start value; public so its bias can be compared. Same checks as above.
// Any thread; allocates.
Result<ArxFit> identifyArxLeastSquares(const std::vector<double>& input_uC,
                                       const std::vector<double>& output_rad, int delay = kPaperDelay);

}  // namespace reachstim::identification
