#pragma once
// Shoulder identification (paper section 2.5.2): with the elevation brake released and the other two
// locked, the medial-deltoid charge ramps to v_low + 0.2 (v_high - v_low), holds until the arm settles,
// then steps to v_low + 0.8 (v_high - v_low); the recorded charge and theta_u samples identify the ARX
// model of equation (7), from which the pole-placement controller is designed.
//
// States: Idle -> RampingIn -> Holding (until still) -> Stepping -> Recorded (or Stopped; the angle guard
// stops the step early, keeping what was recorded). step() and stop() are tick-thread, real-time safe (the
// sample buffers are reserved by the constructor); identify() allocates and runs outside the tick.

#include "engine/common/result.h"
#include "engine/common/stimulation_calibration.h"
#include "engine/common/tick_io.h"
#include "engine/control/pole_placement.h"
#include "engine/identification/arx_identification.h"

#include <vector>

namespace reachstim::setup {

struct StepResponseConfig {
  double low_fraction = 0.2;   // paper 2.5.2
  double high_fraction = 0.8;  // paper 2.5.2
  double ramp_in_s = 1.0;      // brake still locked while the charge reaches the low level
  // The arm settles at the low level for at least hold_s and until it is still (its angle within
  // still_band_rad over still_window_s), at most max_hold_s; the last recorded_hold_s are recorded, so
  // the identification starts from a settled arm.
  double hold_s = 2.0;
  double max_hold_s = 6.0;
  double still_window_s = 0.5;
  double still_band_rad = 0.005;  // 0.3 deg, above the encoder noise
  double recorded_hold_s = 1.0;
  double step_s = 6.0;           // 150 samples after the step
  double angle_guard_rad = 1.9;  // stop the step early above ~110 deg
  // identify() picks the delay with the best simulation fit in [min, max] around the paper's six samples
  // ("typically observed", 2.5.2): each subject's own delay, not an assumed one.
  int delay_min = 4;
  int delay_max = 8;
  control::PolePlacementSpec design;
};

struct ShoulderIdentification {
  identification::ArxFit fit;
  control::RstDesign design;
};

class StepResponseProcedure {
 public:
  enum class State { Idle, RampingIn, Holding, Stepping, Recorded, Stopped };

  StepResponseProcedure(const StepResponseConfig& config = {});

  // Sets the medial deltoid's onset and maximum (from the threshold procedure) and starts.
  void start(const MuscleCalibration& medialDeltoid);
  void stop();
  ActuatorCommand step(const SensorFrame& frame);

  State state() const { return state_; }
  double lowCharge() const { return low_; }
  double highCharge() const { return high_; }
  const std::vector<double>& charges() const { return charges_; }
  const std::vector<double>& angles() const { return angles_; }
  // Progress 0..1 of the recording, for the wizard.
  double progress() const;

  // Identification (best delay in [delay_min, delay_max]) and controller design. Allocates.
  Result<ShoulderIdentification> identify() const;

 private:
  StepResponseConfig config_;
  State state_ = State::Idle;
  double low_ = 0.0;
  double high_ = 0.0;
  bool armStill() const;

  int tick_ = 0;
  int phaseStart_ = 0;
  std::vector<double> charges_;
  std::vector<double> angles_;
};

}  // namespace reachstim::setup
