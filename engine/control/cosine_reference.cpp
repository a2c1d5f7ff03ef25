#include "engine/control/cosine_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace reachstim::control {

CosineReference::CosineReference(int hold_samples, int transition_samples)
    : hold_(std::max(0, hold_samples)), transition_(std::max(1, transition_samples)) {}

double CosineReference::at(long k, double start, double target) const {
  if (k < hold_) {
    return start;
  }
  if (k >= endSample()) {
    return target;  // exact, no rounding left in cos(pi)
  }
  const double phase = std::numbers::pi * static_cast<double>(k - hold_) / transition_;
  return 0.5 * (1.0 - std::cos(phase)) * (target - start) + start;
}

}  // namespace reachstim::control
