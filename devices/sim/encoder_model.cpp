#include "devices/sim/encoder_model.h"

#include <cmath>

namespace reachstim::sim {

EncoderModel::EncoderModel(const SensorParams& params, std::uint64_t seed)
    : noise_rad_(params.encoder_noise_rad), step_rad_(params.encoder_step_rad), rng_(seed) {}

double EncoderModel::read(double true_angle_rad) {
  const double noisy = true_angle_rad + noise_rad_ * normal_(rng_);
  return step_rad_ > 0.0 ? step_rad_ * std::round(noisy / step_rad_) : noisy;
}

}  // namespace reachstim::sim
