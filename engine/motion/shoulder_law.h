#pragma once
// Shoulder flexion/extension (paper 2.5.2, Figure 8): the pole-placement RST controller designed from
// the identified ARX model, driven by the medial deltoid within [threshold, max tolerated], started
// bumpless at the intensity stored at the end of the previous activation, tracking the cosine reference
// of 2.5.3 on angles measured relative to the angle at activation. Tick thread only; RT-safe after
// configure().

#include "engine/control/cosine_reference.h"
#include "engine/control/pole_placement.h"
#include "engine/control/rst_controller.h"
#include "engine/motion/joint_law.h"
#include "engine/motion/motion_config.h"

#include <array>

namespace reachstim::motion {

class ShoulderLaw final : public JointLaw {
 public:
  // Allocates (controller polynomials); call outside the tick.
  void configure(const control::RstDesign& design, double threshold_uC, double max_uC,
                 const MotionConfig& config);
  // The intensity the next activation ramps to (initially the lower bound).
  void setStoredIntensity(double uC) { stored_ = uC; }
  double storedIntensity() const { return stored_; }

  double rampTarget() const override { return stored_; }
  double rampDuration() const override { return rampSeconds_; }
  void activate(double y0, double target) override;
  double step(double measured, double velocity) override;
  double reference() const override { return reference_; }
  bool referenceSettled() const override { return sample_ >= settledSample_; }
  bool saturated() const override { return controller_.saturated(); }
  void applyCharges(double u, MuscleArray& charges) const override;
  // Stores the mean charge of the last MotionConfig::shoulder_store_samples (ours: the last second, not
  // the paper's last sample: the RST turns the encoder noise into about 1 uC of charge noise, and a noisy
  // stored value makes the next start sag; tst_shoulder_law_on_patient).
  void finish(double lastSignal) override;

 private:
  // MotionConfig::shoulder_relaxes_to_zero: the bound drops from the threshold to zero once the output has
  // sat on the threshold for shoulder_relax_after_s with the arm above its reference.
  void relaxIfPinnedAbove(double measured, double u);

  control::RstController controller_;
  control::CosineReference trajectory_;
  double min_ = 0.0;
  double max_ = 0.0;
  double stored_ = 0.0;
  double rampSeconds_ = 1.5;
  double y0_ = 0.0;
  double target_ = 0.0;
  double reference_ = 0.0;
  int sample_ = 0;
  int settledSample_ = 0;
  int storeSamples_ = 25;
  int relaxAfterSamples_ = -1;  // -1: the bound stays at the threshold
  int pinnedSamples_ = 0;
  static constexpr int kStoreWindow = 25;  // 1 s at 25 Hz
  std::array<double, kStoreWindow> recent_{};
};

}  // namespace reachstim::motion
