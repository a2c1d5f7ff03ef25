#pragma once
// The whole set-up session on the virtual patient, with the therapist's hands and eyes simulated:
// the arm is guided to each pose at a human pace, "motion visible" is pressed when the encoder shows the
// joint moving in the muscle's direction, and the simulated user says "maximum tolerated" at their comfort
// limit. The engine's set-up procedures do the work; this only plays the people at the bedside.
// Runs under a virtual clock on the calling thread; allocates.

#include "app/bedside/backends.h"
#include "app/bedside/setup_result.h"
#include "engine/common/result.h"
#include "engine/safety/supervisor.h"
#include "engine/setup/pose_calibration_procedure.h"

#include <functional>

namespace reachstim::bedside {

struct SimulatedSetupOptions {
  double guide_speed_rad_s = 0.6;  // a therapist moves the arm at roughly this pace
  // Between the 12 calibration poses the free arm swings horizontally (measured with the top poses at 105
  // deg elevation, now at most 90, kCalibrationMaxElevation_deg); at 0.6 rad/s a stop there (brakes locked,
  // hands off) let it coast 8-11 deg through the 2.5 Nm brake (S1-S5), so the therapist moves it between
  // poses at half the pace (docs/SAFETY.md).
  double pose_guide_speed_rad_s = 0.3;
  // Ours: each calibration pose records with the arm's weight resting in its shells (brakes locked, hands
  // off); the paper's controller keeps the paper's hand-held poses (pose_calibration_procedure.h).
  setup::PoseLoading pose_loading = setup::PoseLoading::RestingInShells;
  double visible_motion_rad = 0.035;  // 2 deg in the muscle's direction counts as "motion visible"
  double visible_activation = 0.03;   // 3 % of the fibres contracting is visible under the skin
  JointArray rest{0.26, 0.0, 1.2};    // where the therapist teaches the rest pose (hand on the table)
  JointArray mouth{0.61, 0.87, 2.2};  // in front of the mouth (inward rotation, elbow flexed)
  // Called as each phase begins ("thresholds DeltoidMedial", "poses", "step response", "teach mouth",
  // ...) with the bedside time, so a probe can tell which phase a moment belongs to. Optional.
  std::function<void(const std::string& phase, double time_s)> phase_started;
};

// The set-up's safety limits, for the headless bedside and the GUI wizard alike: the exoskeleton's joint
// ranges with 5 deg of slack, and one charge ceiling for every muscle (the search limit while thresholds
// are searched). Any thread.
SafetyLimits setupSafetyLimits(double maxCharge_uC);
// The same joint ranges, each muscle bounded by its calibrated maximum tolerated charge. Any thread.
SafetyLimits setupSafetyLimits(const StimulationCalibration& stimulation);

// Needs a backend with a clock, hands and cues (the virtual patient); an error says so otherwise.
Result<SetupResult> runSimulatedSetup(const Backends& backends, const SimulatedSetupOptions& options = {});

// Between trials (the fatigue watch warned): the set-up's step response recorded and identified again, the
// same procedure the set-up runs; on success `setup`'s step data, model and controller are the new ones
// (the rest of the set-up is kept) and the arm is back at rest. Needs a clock and hands.
Result<bool> reidentifyShoulder(const Backends& backends, SetupResult& setup,
                                const SimulatedSetupOptions& options = {});

}  // namespace reachstim::bedside
