#include "engine/control/pole_placement.h"

#include "engine/common/c_format.h"
#include "engine/control/polynomial.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace reachstim::control {

namespace {

using Eigen::VectorXd;
using cplx = std::complex<double>;

constexpr double kMaxDamping = 1e3;  // beyond this the "second-order system" is two unrelated poles

// Unit step response of w0^2 / (s^2 + 2 D w0 s + w0^2) with w0 = 1. With poles p1 != p2:
// y = 1 + (p2 e^(p1 t) - p1 e^(p2 t)) / (p1 - p2); at D = 1 the limit 1 - (1 + t) e^-t.
double stepResponse(double damping, double t) {
  if (std::abs(damping - 1.0) < 1e-6) {
    return 1.0 - (1.0 + t) * std::exp(-t);
  }
  const cplx root = std::sqrt(cplx(damping * damping - 1.0));
  const cplx p1 = -damping + root, p2 = -damping - root;
  return (1.0 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2)).real();
}

// First time the response reaches `level`: march until it is crossed, then bisect. The response rises
// monotonically up to its first peak (which is >= 1), so the first crossing is the one marched to.
double firstCrossing(double damping, double level) {
  const double dt = 0.002 * std::max(1.0, damping);
  double lo = 0.0, hi = dt;
  while (stepResponse(damping, hi) < level) {
    lo = hi;
    hi += dt;
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stepResponse(damping, mid) < level ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

VectorXd monicQuadratic(const std::array<cplx, 2>& z) {
  VectorXd p(3);
  p << 1.0, -(z[0] + z[1]).real(), (z[0] * z[1]).real();
  return p;
}

Result<bool> checkInputs(const identification::ArxModel& m, const PolePlacementSpec& spec) {
  if (!std::isfinite(m.b0) || !std::isfinite(m.a1) || !std::isfinite(m.a2)) {
    return Error{"model coefficients must be finite numbers"};
  }
  if (m.b0 == 0.0) {
    return Error{"b0 = 0: the stimulation has no effect on the angle, no controller can be designed"};
  }
  if (m.delay < 1 || m.delay > identification::kMaxDelay) {
    return Error{"delay must be between 1 and " + std::to_string(identification::kMaxDelay) + " samples"};
  }
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(spec.tr1) || !positive(spec.tr2)) {
    return Error{"rise times must be positive, got tr1 = " + formatC("%f", spec.tr1) +
                 " s, tr2 = " + formatC("%f", spec.tr2) + " s"};
  }
  if (!positive(spec.d1) || !positive(spec.d2) || spec.d1 > kMaxDamping || spec.d2 > kMaxDamping) {
    return Error{"damping factors must be in (0, 1000], got d1 = " + formatC("%f", spec.d1) +
                 ", d2 = " + formatC("%f", spec.d2)};
  }
  if (!positive(spec.sample_period)) {
    return Error{"the sample period must be positive"};
  }
  return true;
}

}  // namespace

double normalisedRiseTime(double damping) {
  if (!(damping > 0.0) || !(damping <= kMaxDamping)) {
    return std::nan("");
  }
  return firstCrossing(damping, 0.9) - firstCrossing(damping, 0.1);
}

std::array<std::complex<double>, 2> discretePolePair(double rise_time, double damping, double sample_period) {
  const double w0 = normalisedRiseTime(damping) / rise_time;
  const cplx root = std::sqrt(cplx(damping * damping - 1.0));
  const cplx s1 = w0 * (-damping + root), s2 = w0 * (-damping - root);
  return {std::exp(s1 * sample_period), std::exp(s2 * sample_period)};
}

Result<RstDesign> designPolePlacement(const identification::ArxModel& model, const PolePlacementSpec& spec) {
  if (auto ok = checkInputs(model, spec); !ok) {
    return Error{ok.error()};
  }
  const int d = model.delay;
  const int n = std::max(d, 2);
  RstDesign design;
  VectorXd a2(3);
  a2 << 1.0, model.a1, model.a2;
  design.A = shiftUp(a2, n - 2);
  design.B = shiftUp(VectorXd::Constant(1, model.b0), n - d);

  const auto z1 = discretePolePair(spec.tr1, spec.d1, spec.sample_period);
  const auto z2 = discretePolePair(spec.tr2, spec.d2, spec.sample_period);
  design.A_cl1 = monicQuadratic(z1);
  design.A_cl2 = monicQuadratic(z2);
  design.A_cl = shiftUp(multiply(design.A_cl1, design.A_cl2), 2 * n - 4);

  // Sylvester matrix of (1 - q) A and B: unknowns R_bar (n coefficients) then S (n + 1), 2n + 1
  // equations, one per coefficient of A_cl (row i <-> power 2n - i).
  VectorXd oneMinusQ(2);
  oneMinusQ << -1.0, 1.0;
  const VectorXd p = multiply(oneMinusQ, design.A);  // degree n + 1
  const int size = 2 * n + 1;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  for (int j = 0; j < n; ++j) {
    m.block(j, j, p.size(), 1) = p;
  }
  for (int j = 0; j <= n; ++j) {
    m.block(d + j, n + j, design.B.size(), 1) = design.B;  // B = b0 q^(n-d) starts at row d + j
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  if (!lu.isInvertible()) {
    return Error{"(1 - q) A and B have a common factor: the Diophantine equation has no solution"};
  }
  const VectorXd x = lu.solve(design.A_cl);
  if (!x.allFinite() || (m * x - design.A_cl).norm() > 1e-8 * design.A_cl.norm()) {
    return Error{"the Diophantine equation is too ill-conditioned for this model"};
  }
  design.R_bar = x.head(n);
  design.S = x.tail(n + 1);
  design.R = multiply(oneMinusQ, design.R_bar);
  design.A_aw = shiftUp(design.A_cl2, n - 2);
  design.T = design.A_aw * (evaluate(design.A_cl1, 1.0) / evaluate(design.B, 1.0));

  for (const auto& pair : {z1, z2}) {
    design.closed_loop_poles.insert(design.closed_loop_poles.end(), pair.begin(), pair.end());
  }
  design.closed_loop_poles.resize(static_cast<size_t>(2 * n), cplx(0.0, 0.0));
  return design;
}

}  // namespace reachstim::control
