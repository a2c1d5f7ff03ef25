#pragma once
// Shoulder identification (paper section 2.5.2): with the elevation brake released and the other two
// locked, the medial-deltoid charge ramps to v_low + 0.2 (v_high - v_low), holds until the arm settles,
// then steps to v_low + 0.7 (v_high - v_low) (the paper's 0.8, lowered: see high_fraction); the recorded
// charge and theta_u samples identify the ARX model of equation (7), from which the pole-placement
// controller is designed. After the step the charge ramps back to v_low with the brake still released, so
// the muscle lowers the arm to where its brake holds it instead of the brake catching it at the step's top.
//
// States: Idle -> RampingIn -> Holding (until still) -> Stepping -> Lowering -> Recorded (or Stopped; the
// angle guard ends the step early, keeping what was recorded; the samples are complete once Lowering
// begins; a locked joint sliding through its brake starts Lowering at once, and nothing is identified).
// step() and stop() are tick-thread, real-time safe (the sample buffers are reserved by the constructor);
// identify() allocates and runs outside the tick.

#include "engine/common/result.h"
#include "engine/common/stimulation_calibration.h"
#include "engine/common/tick_io.h"
#include "engine/control/pole_placement.h"
#include "engine/identification/arx_identification.h"
#include "engine/setup/holding_check.h"

#include <limits>

#include <vector>

namespace reachstim::setup {

struct StepResponseConfig {
  double low_fraction = 0.2;  // paper 2.5.2
  // Paper 2.5.2 steps to 0.8. At 0.8 the shoulder rose so fast that a stop in the step (zero charge,
  // brake locked) let the muscle's decaying torque (0.1-0.3 s, docs/VIRTUAL_PATIENT.md 1.2) carry it
  // 5.5 / 6.8 deg on S1 / S5 through the locking brake; at 0.7 at most 4.2 deg (bench_arm_drop,
  // docs/SAFETY.md "The arm never falls"), and the identification keeps eq. (7) with a delay of 5 samples on
  // S1, S3-S5 as at 0.8 (S2 4, was 5; README "Shoulder model delay"). 0.6 gave 4 samples on three subjects.
  double high_fraction = 0.7;
  double ramp_in_s = 1.0;  // brake still locked while the charge reaches the low level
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
  // After the step the charge ramps from v_high back to v_low over lower_s, the elevation brake released:
  // the muscle lowers the arm towards where it settled before the step, a pose its brake holds, and the
  // brake locks there. Locked at the step's top instead (up to 100 deg, the muscle still contracting), the
  // arm of some random subjects slid 10-11 deg through the brake and the supervisor stopped the set-up;
  // ramped down to zero, a heavy arm sank below the exoskeleton's range (docs/SAFETY.md "The arm never
  // falls"). 3 s: slower than the arm follows, so it is still moving slowly when the brake locks.
  double lower_s = 3.0;
  // The two locked joints (rotation, elbow) are watched from the hold on: one sliding through its brake
  // while the shoulder moves (the forearm's load grows as the upper arm rises) ends the step at once with
  // the lowering ramp, and identify() says the brakes cannot hold the arm, before the supervisor would stop
  // a 10 deg slide (4 of the 1000 random subjects of `soak --seed 1`, docs/SAFETY.md).
  HoldingCheckConfig locked_joints{std::numeric_limits<double>::infinity()};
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
  enum class State { Idle, RampingIn, Holding, Stepping, Lowering, Recorded, Stopped };

  StepResponseProcedure(const StepResponseConfig& config = {});

  // Sets the medial deltoid's onset and maximum (from the threshold procedure) and starts.
  void start(const MuscleCalibration& medialDeltoid);
  void stop();
  ActuatorCommand step(const SensorFrame& frame);

  State state() const { return state_; }
  // Stimulating or moving the arm (RampingIn .. Lowering); the static one for a published state.
  static bool running(State state);
  bool running() const { return running(state_); }
  double lowCharge() const { return low_; }
  double highCharge() const { return high_; }
  const std::vector<double>& charges() const { return charges_; }
  const std::vector<double>& angles() const { return angles_; }
  // Progress 0..1 of the recording, for the wizard.
  double progress() const;

  // A locked joint slid through its brake during the step (the step was cut short; identify() refuses).
  bool lockedJointSlid() const { return lockedJoints_.state() == HoldingCheck::State::Slid; }

  // Identification (best delay in [delay_min, delay_max]) and controller design; refused, saying which joint
  // slid how far, after lockedJointSlid() (in any state). Allocates.
  Result<ShoulderIdentification> identify() const;

 private:
  StepResponseConfig config_;
  State state_ = State::Idle;
  double low_ = 0.0;
  double high_ = 0.0;
  double lowerFrom_ = 0.0;  // the charge the lowering ramp starts from
  HoldingCheck lockedJoints_;
  bool armStill() const;
  void beginLowering(double charge);

  int tick_ = 0;
  int phaseStart_ = 0;
  std::vector<double> charges_;
  std::vector<double> angles_;
};

}  // namespace reachstim::setup
