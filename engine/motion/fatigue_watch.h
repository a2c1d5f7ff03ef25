#pragma once
// Beyond the paper: the fatigue watch. Over a long session the stimulated muscles tire (the same charge
// gives less torque, VIRTUAL_PATIENT.md 1.4) and the shoulder model identified at set-up drifts. Per
// movement the watch measures, for each muscle, the headroom 1 - needed / maximum (needed: the highest
// one-second mean of the charge the controller commanded, so the RST's charge noise does not count; the
// maximum: the calibrated maximum tolerated charge). Some movements of a task need a muscle near its
// maximum on a fresh arm (the drinking task's mouth on the biceps), so low headroom alone is not fatigue:
// a muscle is flagged when its headroom is below `min_headroom` and the movement needs `min_growth` more
// charge than it did the first time in this session (FatigueBaseline, carried across the trials as the
// learning table is). For the shoulder elevation it also measures the RMS prediction error of the
// identified ARX model (eq. 7, on differences so the operating point's offset drops out) while its
// controller runs, relative to the same error on the set-up's step response; a ratio above
// `max_error_ratio` is flagged too. A flag is a warning: the therapist is told (event `fatigue_warning`,
// the GUI's banner) and may identify the shoulder again between trials (`trial --reidentify auto`).
//
// configure() allocates nothing but runs outside the tick; sample() and endMovement(): tick thread,
// real-time safe.

#include "engine/common/arm.h"
#include "engine/common/stimulation_calibration.h"
#include "engine/identification/arx_model.h"

#include <array>
#include <vector>

namespace reachstim::motion {

struct FatigueWatchConfig {
  // Warn when a movement needed more than 80 % of a muscle's maximum. On S1 (tst_fatigue_watch) the hand
  // raised from rest leaves the medial deltoid and biceps 39 % / 37 % fresh, 14 % / 17 % after two minutes
  // at the comfort limit.
  double min_headroom = 0.20;
  double min_growth = 0.15;       // and the movement needed 15 % more charge than the first time
  double max_error_ratio = 2.0;   // warn when the shoulder model predicts half as well as at set-up
  int min_shoulder_samples = 50;  // 2 s of shoulder control before its error counts
  // How far ahead the model predicts the elevation (samples; 1 = the one-step error). Measured on S1
  // (tst_fatigue_watch), fresh / after two minutes at the comfort limit: 0.99x / 1.00x the set-up value one
  // step ahead, 1.01x / 1.02x ten steps, 1.04x / 1.04x 25 steps: the RST makes up for the weaker muscle and
  // the prediction error does not show this fatigue, the headroom does. The check stays for a model that
  // no longer fits at all (electrodes moved, a changed delay).
  int prediction_horizon_samples = 1;
};

// Per task movement and muscle: the charge the movement needed the first time in this session (0 = not yet).
// Plain data; carried across trials by the caller.
struct FatigueBaseline {
  static constexpr int kMaxMovements = 32;
  std::array<std::array<double, kMuscleCount>, kMaxMovements> first_needed_uC{};
};

// What one movement showed.
struct FatigueVerdict {
  std::array<double, kMuscleCount> headroom{1.0, 1.0, 1.0, 1.0};  // 1 for a muscle not used
  std::array<double, kMuscleCount> growth{};  // needed / first time needed - 1 (0 without a first time)
  double error_ratio = 0.0;                   // 0 when the shoulder did not run long enough
  std::array<bool, kMuscleCount> low_headroom{};
  bool model_drift = false;
  bool warning() const {
    return model_drift || low_headroom[0] || low_headroom[1] || low_headroom[2] || low_headroom[3];
  }
};

// RMS error of `model`'s prediction `horizon` samples ahead (1 = one-step) on a recorded input/output pair
// (rad); 0 when too short. Any thread; real-time safe.
double predictionErrorRms(const identification::ArxModel& model, int horizon,
                          const std::vector<double>& charges_uC, const std::vector<double>& angles_rad);

class FatigueWatch {
 public:
  static constexpr int kMaxHorizon = 25;
  // baseline_rad: predictionErrorRms (at config.prediction_horizon_samples) on the step response the model
  // was identified from.
  void configure(const StimulationCalibration& stimulation, const identification::ArxModel& shoulder,
                 double baseline_rad, const FatigueWatchConfig& config = {});
  // Every tick of a movement: the commanded charges, the measured elevation and whether the shoulder's
  // controller is closed-loop this tick.
  void sample(const MuscleArray& charges_uC, double shoulderAngle_rad, bool shoulderActive);
  // Movement `movement` (its ordinal in the task; -1: none) ended: its verdict, and the watch starts afresh
  // for the next one.
  FatigueVerdict endMovement(int movement);
  // What the session's first repetitions needed (kept across trials by the caller).
  void setBaseline(const FatigueBaseline& baseline) { baseline_ = baseline; }
  const FatigueBaseline& baseline() const { return baseline_; }

 private:
  static constexpr int kWindow = 25;  // 1 s at 25 Hz
  static constexpr int kHistory = 2 * kMaxHorizon + identification::kMaxDelay + 4;
  FatigueWatchConfig config_;
  StimulationCalibration stimulation_{};
  identification::ArxModel model_;
  double baseline_rad_ = 0.0;
  int horizon_ = 1;
  std::array<std::array<double, kWindow>, kMuscleCount> window_{};
  std::array<double, kMuscleCount> windowSum_{};
  std::array<double, kMuscleCount> needed_{};
  FatigueBaseline baseline_;
  int windowCount_ = 0;
  // The shoulder's recent charge and angle; the run of consecutive active samples they cover.
  std::array<double, kHistory> u_{};
  std::array<double, kHistory> y_{};
  int run_ = 0;
  double errorSquares_ = 0.0;
  int errorCount_ = 0;
};

}  // namespace reachstim::motion
