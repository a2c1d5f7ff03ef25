#pragma once
// The exoskeleton's magnetic angle encoders (Vert-X, paper 2.2): white noise plus quantisation.

#include "devices/sim/subject.h"

#include <random>

namespace reachstim::sim {

class EncoderModel {
 public:
  // Any thread before the simulation starts; not real-time safe.
  EncoderModel(const SensorParams& params, std::uint64_t seed);
  // One reading of the true angle. Tick thread; real-time safe.
  double read(double true_angle_rad);

 private:
  double noise_rad_, step_rad_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace reachstim::sim
