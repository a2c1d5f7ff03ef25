#include "engine/identification/arx_model.h"

#include <cmath>
#include <limits>

namespace reachstim::identification {

bool isStable(const ArxModel& m) {
  // Jury's test for z^2 + a1 z + a2: |a2| < 1 and |a1| < 1 + a2. NaN fails both.
  return std::abs(m.a2) < 1.0 && std::abs(m.a1) < 1.0 + m.a2;
}

double staticGain(const ArxModel& m) {
  const double den = 1.0 + m.a1 + m.a2;
  if (den == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return m.b0 / den;
}

std::vector<double> simulateArx(const ArxModel& m, const std::vector<double>& u, double y0) {
  const auto n = static_cast<long>(u.size());
  const long d = m.delay > 0 ? m.delay : 0;  // a non-causal delay is meaningless: treat it as none
  std::vector<double> dev(u.size(), 0.0);
  for (long k = 0; k < n; ++k) {
    const double y1 = k >= 1 ? dev[k - 1] : 0.0;
    const double y2 = k >= 2 ? dev[k - 2] : 0.0;
    const double uk = k >= d ? u[k - d] : 0.0;
    dev[k] = -m.a1 * y1 - m.a2 * y2 + m.b0 * uk;
  }
  for (double& y : dev) {
    y += y0;
  }
  return dev;
}

}  // namespace reachstim::identification
