#include "engine/motion/shoulder_law.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

void ShoulderLaw::configure(const control::RstDesign& design, double threshold_uC, double max_uC,
                            const MotionConfig& config) {
  min_ = threshold_uC;
  max_ = max_uC;
  stored_ = std::clamp(stored_, min_, max_);
  rampSeconds_ = config.shoulder_ramp_s;
  storeSamples_ = std::clamp(config.shoulder_store_samples, 1, kStoreWindow);
  trajectory_ = control::CosineReference(config.reference_hold_samples, config.reference_transition_samples);
  settledSample_ = config.reference_hold_samples + config.reference_transition_samples;
  relaxAfterSamples_ =
      config.shoulder_relaxes_to_zero
          ? std::max(1, static_cast<int>(std::lround(config.shoulder_relax_after_s / kSamplePeriod)))
          : -1;
  controller_.configure(design, min_, max_);
}

void ShoulderLaw::activate(double y0, double target) {
  y0_ = y0;
  target_ = target;
  sample_ = 0;
  reference_ = y0;
  // Angles relative to the activation angle avoid the transient an absolute offset would cause (2.5.2).
  controller_.setLimits(min_, max_);
  controller_.reset(std::clamp(stored_, min_, max_), 0.0, 0.0);
  pinnedSamples_ = 0;
}

double ShoulderLaw::step(double measured, double) {
  reference_ = trajectory_.at(sample_, y0_, target_);
  const double u = controller_.step(reference_ - y0_, measured - y0_);
  relaxIfPinnedAbove(measured, u);
  recent_[sample_ % kStoreWindow] = u;
  ++sample_;
  return u;
}

void ShoulderLaw::relaxIfPinnedAbove(double measured, double u) {
  if (relaxAfterSamples_ < 0 || pinnedSamples_ >= relaxAfterSamples_) {
    return;  // never relaxes (the paper), or already relaxed in this activation
  }
  const bool pinnedLow = controller_.saturated() && u <= min_;
  pinnedSamples_ = pinnedLow && measured > reference_ ? pinnedSamples_ + 1 : 0;
  if (pinnedSamples_ >= relaxAfterSamples_) {
    controller_.setLimits(0.0, max_);
  }
}

void ShoulderLaw::finish(double lastSignal) {
  const int n = std::min(sample_, storeSamples_);
  if (n == 0) {
    stored_ = lastSignal;
    return;
  }
  double sum = 0.0;
  for (int i = 1; i <= n; ++i) {  // the n newest samples
    sum += recent_[static_cast<std::size_t>((sample_ - i) % kStoreWindow)];
  }
  stored_ = std::clamp(sum / n, min_, max_);
}

void ShoulderLaw::applyCharges(double u, MuscleArray& charges) const {
  charges[index(Muscle::DeltoidMedial)] = u;
}

}  // namespace reachstim::motion
