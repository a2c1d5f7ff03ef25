#include "engine/identification/arx_identification.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <sstream>
#include <string>

namespace reachstim::identification {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Theta = Eigen::Vector4d;  // a1, a2, b0, c

constexpr int kRefinements = 6;        // refined (prefiltered) IV passes after the basic IV step
constexpr double kMaxCondition = 1e9;  // of the column-scaled normal matrix

// The recording centred on its first sample: the constant term makes the estimates independent of
// this choice, and centring keeps the normal equations well scaled.
struct Data {
  std::vector<double> u, y;
  int d = kPaperDelay;
  int k0 = kPaperDelay;  // first sample with a complete regressor
  double u0 = 0.0, y_ref = 0.0;
};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

Result<Data> prepare(const std::vector<double>& u, const std::vector<double>& y, int delay) {
  if (delay < 1 || delay > kMaxDelay) {
    return Error{"delay must be between 1 and " + std::to_string(kMaxDelay) + " samples, got " +
                 std::to_string(delay)};
  }
  if (u.size() != y.size()) {
    return Error{"input has " + std::to_string(u.size()) + " samples but output has " +
                 std::to_string(y.size())};
  }
  const auto n = static_cast<int>(u.size());
  if (n < minimumSamples(delay)) {
    return Error{"too short: " + std::to_string(n) + " samples, need at least " +
                 std::to_string(minimumSamples(delay)) + " for delay " + std::to_string(delay)};
  }
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(u[k]) || !std::isfinite(y[k])) {
      return Error{"sample " + std::to_string(k) + " is not a finite number"};
    }
  }
  Data data;
  data.d = delay;
  data.k0 = std::max(2, delay);
  data.u0 = u.front();
  data.y_ref = y.front();
  data.u.resize(u.size());
  data.y.resize(y.size());
  for (int k = 0; k < n; ++k) {
    data.u[k] = u[k] - data.u0;
    data.y[k] = y[k] - data.y_ref;
  }
  // Only inputs that still reach an output within the record count as excitation.
  const auto uEnd = data.u.begin() + (n - delay);
  const double uSpan = *std::max_element(data.u.begin(), uEnd) - *std::min_element(data.u.begin(), uEnd);
  if (!(uSpan > 1e-9 * (1.0 + std::abs(data.u0)))) {
    return Error{"the charge is constant (before the last " + std::to_string(delay) +
                 " samples): no excitation to identify from"};
  }
  const auto [yMin, yMax] = std::minmax_element(data.y.begin(), data.y.end());
  if (!(*yMax - *yMin > 1e-12)) {
    return Error{"the angle never changes: the muscle did not respond"};
  }
  return data;
}

// Rows k = k0 .. n-1 of [-s(k-1), -s(k-2), u(k-d), one(k)]: s = y gives the regressors, s = a
// simulated output the instruments; u and one are the (possibly prefiltered) input and constant.
MatrixXd regressors(const std::vector<double>& s, const std::vector<double>& u,
                    const std::vector<double>& one, const Data& data) {
  const int rows = static_cast<int>(s.size()) - data.k0;
  MatrixXd m(rows, 4);
  for (int r = 0; r < rows; ++r) {
    const int k = data.k0 + r;
    m.row(r) << -s[k - 1], -s[k - 2], u[k - data.d], one[k];
  }
  return m;
}

VectorXd targets(const std::vector<double>& y, const Data& data) {
  const int rows = static_cast<int>(y.size()) - data.k0;
  return Eigen::Map<const VectorXd>(y.data() + data.k0, rows);
}

// theta = (Z' Phi)^-1 Z' Y, with columns scaled so the conditioning check means something.
Result<Theta> solveIv(const MatrixXd& z, const MatrixXd& phi, const VectorXd& y) {
  VectorXd scale(4);
  for (int j = 0; j < 4; ++j) {
    const double norm = phi.col(j).norm();
    if (!(norm > 0.0)) {
      return Error{"a regressor is identically zero: the data cannot identify the model"};
    }
    scale[j] = 1.0 / norm;
  }
  const MatrixXd zs = z * scale.asDiagonal();
  const MatrixXd m = zs.transpose() * (phi * scale.asDiagonal());
  Eigen::JacobiSVD<MatrixXd> svd(m);
  const auto& sv = svd.singularValues();
  if (!(sv[3] > 0.0) || sv[0] / sv[3] > kMaxCondition || !std::isfinite(sv[0])) {
    return Error{
        "the data are not informative enough to identify the model (ill-conditioned); "
        "record a clear step in the charge"};
  }
  const VectorXd scaled = m.fullPivLu().solve(zs.transpose() * y);
  return Theta(scale.cwiseProduct(scaled));
}

ArxModel toModel(const Theta& t, int delay) {
  return ArxModel{t[2], t[0], t[1], delay};
}

double restOutput(const Theta& t) {
  return t[3] / (1.0 + t[0] + t[1]);
}

// Noise-free simulated output (centred coordinates) of a candidate, from rest at the first charge.
Result<std::vector<double>> simulate(const Theta& t, const Data& data) {
  const double rest = restOutput(t);
  if (!std::isfinite(rest)) {
    return Error{"model has a pole at 1"};
  }
  auto x = simulateArx(toModel(t, data.d), data.u, rest);
  for (double v : x) {
    if (!std::isfinite(v)) {
      return Error{"simulated output diverges"};
    }
  }
  return x;
}

// 1/A_t(q) applied from rest. The centred recording starts at rest, so zero initial state fits it.
std::vector<double> prefilter(const std::vector<double>& s, const Theta& t) {
  std::vector<double> f(s.size());
  for (size_t k = 0; k < s.size(); ++k) {
    f[k] = s[k] - (k >= 1 ? t[0] * f[k - 1] : 0.0) - (k >= 2 ? t[1] * f[k - 2] : 0.0);
  }
  return f;
}

// The same polynomial with roots outside the unit circle mirrored inside (z -> 1/conj(z)), roots on it
// pulled to radius 0.99. Only used to simulate instruments and the prefilter.
Theta stabilised(const Theta& t) {
  if (isStable(toModel(t, 1))) {
    return t;
  }
  const std::complex<double> disc = std::sqrt(std::complex<double>(t[0] * t[0] - 4.0 * t[1]));
  std::complex<double> roots[2] = {(-t[0] + disc) / 2.0, (-t[0] - disc) / 2.0};
  for (auto& z : roots) {
    const double r = std::abs(z);
    if (r >= 1.0) {
      z = r > 1.0 / 0.99 ? 1.0 / std::conj(z) : z * (0.99 / r);
    }
  }
  Theta s = t;
  s[0] = -(roots[0] + roots[1]).real();
  s[1] = (roots[0] * roots[1]).real();
  return s;
}

ArxFit finish(const Theta& t, const Data& data, const std::vector<double>& ySim) {
  const double mean = std::accumulate(data.y.begin(), data.y.end(), 0.0) / static_cast<double>(data.y.size());
  double err = 0.0, spread = 0.0;
  for (size_t k = 0; k < data.y.size(); ++k) {
    err += (data.y[k] - ySim[k]) * (data.y[k] - ySim[k]);
    spread += (data.y[k] - mean) * (data.y[k] - mean);
  }
  ArxFit fit;
  fit.model = toModel(t, data.d);
  fit.fit_percent = 100.0 * (1.0 - std::sqrt(err / spread));
  fit.input_offset_uC = data.u0;
  fit.output_offset_rad = data.y_ref + restOutput(t);
  return fit;
}

Result<ArxFit> checkedFit(const Theta& t, const Data& data) {
  const ArxModel m = toModel(t, data.d);
  if (!isStable(m)) {
    return Error{"the identified model is unstable (a1 = " + fmt(m.a1) + ", a2 = " + fmt(m.a2) +
                 "): the data do not show a settling response"};
  }
  auto ySim = simulate(t, data);
  if (!ySim) {
    return Error{ySim.error()};
  }
  return finish(t, data, *ySim);
}

Result<Theta> leastSquares(const Data& data) {
  const std::vector<double> one(data.y.size(), 1.0);
  const MatrixXd phi = regressors(data.y, data.u, one, data);
  return solveIv(phi, phi, targets(data.y, data));
}

// One IV pass with instruments simulated from the estimate t. With `refined`, the data, instruments and
// the constant regressor are all prefiltered by 1/A_t(q) first (Young's simplified refined IV, SRIV).
Result<Theta> ivPass(const Theta& t, const Data& data, bool refined) {
  auto x = simulate(t, data);
  if (!x) {
    return Error{x.error()};
  }
  std::vector<double> one(data.y.size(), 1.0);
  if (!refined) {
    return solveIv(regressors(*x, data.u, one, data), regressors(data.y, data.u, one, data),
                   targets(data.y, data));
  }
  const auto yf = prefilter(data.y, t);
  const auto uf = prefilter(data.u, t);
  const auto onef = prefilter(one, t);
  return solveIv(regressors(prefilter(*x, t), uf, onef, data), regressors(yf, uf, onef, data),
                 targets(yf, data));
}

}  // namespace

int minimumSamples(int delay) {
  return 3 * (delay + 2) + 20;
}

Result<ArxFit> identifyArxLeastSquares(const std::vector<double>& input_uC,
                                       const std::vector<double>& output_rad, int delay) {
  auto data = prepare(input_uC, output_rad, delay);
  if (!data) {
    return Error{data.error()};
  }
  auto t = leastSquares(*data);
  if (!t) {
    return Error{t.error()};
  }
  return checkedFit(*t, *data);
}

Result<ArxFit> identifyArxIv(const std::vector<double>& input_uC, const std::vector<double>& output_rad,
                             int delay) {
  auto data = prepare(input_uC, output_rad, delay);
  if (!data) {
    return Error{data.error()};
  }
  auto ls = leastSquares(*data);
  if (!ls) {
    return Error{ls.error()};
  }
  // Each pass simulates its instruments from the previous estimate, mirrored into the unit circle if
  // it came out unstable: a heavily biased LS start (much output noise) can give an unstable first IV
  // estimate, yet the instruments from its stabilised version still lead to a good one.
  Theta best = *ls;
  for (int pass = 0; pass <= kRefinements; ++pass) {
    auto next = ivPass(stabilised(best), *data, pass > 0);
    if (!next) {
      if (pass == 0) {
        return Error{"instrumental-variable step failed: " + next.error()};
      }
      break;
    }
    best = *next;
  }
  return checkedFit(best, *data);
}

}  // namespace reachstim::identification
