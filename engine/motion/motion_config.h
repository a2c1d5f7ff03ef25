#pragma once
// The constants of the sequential real-time controller (paper sections 2.5.2-2.5.5). Where the paper is
// ambiguous or contradicts itself, the value used here was chosen on the virtual patient; each such
// constant says so.

#include <cmath>
#include <optional>
#include <string_view>

namespace reachstim::motion {

inline constexpr double kDeg = M_PI / 180.0;

struct MotionConfig {
  // Deactivation rules, paper 2.5.2 (same for all three joints, 2.5.4/2.5.5 "in analogy").
  double tolerance_rad = 1.0 * kDeg;   // |r - y| < 1 deg
  double saturation_limit_s = 2.0;     // control signal saturated continuously for > 2 s
  double activation_timeout_s = 15.0;  // controller active for > 15 s

  // Shoulder flexion/extension (2.5.2, 2.5.3).
  double shoulder_ramp_s = 1.5;  // ramp to the stored intensity before the brake is released
  // Samples the cosine reference holds the initial angle after brake release. The paper prints N1 = 69
  // (2.76 s); on the virtual patient the bumpless RST start needs far less settling, and 25 samples (1 s)
  // gave the same accuracy with 1.8 s less per shoulder movement.
  int reference_hold_samples = 25;
  // Samples of the cosine transition. The paper prints N = 150 "corresponding to 3 s", but 150 samples at
  // 25 Hz are 6 s; we take the 3 s (N = 75), which the virtual patient follows within the 1 deg band.
  int reference_transition_samples = 75;

  // Beyond the paper: the shoulder's law may lower the medial deltoid's charge to zero, not only to its
  // threshold (paper 2.5.2 bounds the RST's output to [threshold, maximum]). The set-up's threshold is where
  // the therapist sees the contraction (a few per cent of the fibres, docs/VIRTUAL_PATIENT.md), so at it the
  // deltoid still pulls: where the weight support nearly balances the arm the shoulder could not sink below
  // about 23 deg (random cohort seed 1, R15: every `rest` ended saturated 5-9 cm off).
  // The bound drops to zero only once the output has sat on the threshold for shoulder_relax_after_s with
  // the arm above its reference, i.e. only when the threshold itself holds the arm up. From the start of
  // every activation (the last stop's rule) the RST drove the charge through the muscle's dead zone below
  // the threshold, which its linear model does not know: on cohort seed 2, R06's shoulder then swung 3 deg
  // between zero and the maximum and the jolts slid the locked elbow 10 deg through its brake. Measured
  // with the elbow catch below, after 0.5 s seed 1 completed 99 of 100 trials, after 1 s 100 of 100.
  bool shoulder_relaxes_to_zero = true;
  double shoulder_relax_after_s = 1.0;

  // Shoulder horizontal rotation (2.5.4). The paper prints c_r = 0.3 uC per sample; on the virtual patient
  // that drives the rotation into the 1 deg band at 40-60 deg/s with the deltoid near its maximum, and the
  // muscle's delay then slides the joint 10-20 deg through the 2.5 Nm brake after the lock. 0.1 uC per
  // sample (2.5 uC/s) reaches the same targets a little later and stops where it locks.
  double rotation_slope_uC = 0.1;

  // Elbow (2.5.5). The paper prints c_e = 6.7 nAs per sample; that is 0.0067 uC per sample, which would
  // need over 30 s to ramp the biceps through its range. We use 0.04 uC per sample (1 uC/s), chosen on the
  // virtual patient: the biceps range (a few uC) is crossed in seconds, and slower than 0.067 so the
  // forearm does not slide through the 1.5 Nm brake after the lock.
  double elbow_slope_uC = 0.04;
  double elbow_ramp_s = 1.0;  // ramp-up before brake release (2.5.5)
  // The ramp-up goes to this share of the charge the last activation ended (was locked) with. The paper
  // (2.5.5) takes 50 %, "to prevent the forearm from rapidly falling down"; on the virtual patient half the
  // charge is below the biceps' threshold or holding charge, and the forearm fell at 40-60 deg/s when the
  // brake released, in extensions and flexions alike (S5's retract starts with a 4 deg flexion from 126
  // deg: it fell 30 deg first, and a stop in that fall slid it 5.2 deg through the brake, docs/SAFETY.md
  // "The arm never falls"). The whole charge held the forearm where it was locked, so releasing the brake
  // does not drop it; the biceps carries the forearm through the movement and its decaying torque helps
  // the brake after a stop. Against 0.5 (S1-S5 study, 25 trials / random cohort, 20 x 5, seed 1): reached
  // 190 vs 190 of 200 / 622 of 684 vs 601 of 668, task success 25 vs 25 / 71 vs 66 of 100, task 50.7 vs
  // 64.3 s / 45.4 vs 57.5 s, elbow slide after the lock p95 2.3 vs 4.9 / 3.3 vs 9.1 deg; mean exoskeleton
  // error 1.83 vs 1.89 / 2.20 vs 2.00 cm (tracker 1.09 vs 1.01 / 1.07 vs 1.20). The whole charge for
  // flexions only cost two task failures on S1-S5 and kept the 9 deg slides; for extensions only it kept
  // S5's retract drop (5.6 deg).
  double elbow_ramp_fraction = 1.0;

  // Beyond the paper: the error rule of the sign-integral joints judges the angle predicted this far
  // ahead (measured + velocity x lead), because their muscles keep pulling for the ~0.2 s of delay and
  // activation after the lock and the weak brakes (2.5 / 1.5 Nm) cannot stop a joint that still moves.
  // 0 = the paper's rule on the measured angle. With the speed bound below the joints arrive slower and
  // slide less (elbow flexion 0.1 deg median after the lock), and 0.08 s locked them 1.3-1.5 deg short
  // (median) on S1-S5; 0.04 s locks them within 0.2 deg of the target (median).
  double rotation_lead_s = 0.04;
  double elbow_lead_s = 0.04;
  // Beyond the paper: the band the sign-integral joints lock in (measured or predicted angle). The paper's
  // 1 deg locks anywhere up to 1 deg short, and a joint that then settles 0.5 deg further back misses the
  // 1.5 deg a movement is `reached` by (on S1-S5 the band edge was where most misses locked). 0.5 deg is
  // 2.5 x the encoder noise, so the joint is not kept hunting for noise; the shoulder keeps the paper's
  // 1 deg (its RST tracks the cosine reference and arrives slowly already). 0 = tolerance_rad.
  double rotation_lock_band_rad = 0.5 * kDeg;
  double elbow_lock_band_rad = 0.5 * kDeg;

  // Beyond the paper: the approach speed bound of the sign-integral joints (approach_speed.h); 0 = none,
  // the paper's law. While the joint moves toward its target faster than |error| / approach_s, within
  // [approach_min, limit], its law eases off instead of pulling on. Chosen on S1-S5 and the random cohort
  // (seed 1): the elbow limit of 25 deg/s keeps the flexions at 22 deg/s at the lock (was 45) with 0.1 deg
  // slide; 20 deg/s cost 3.5 s per task for no more reached movements, 30 deg/s missed more. The rotation
  // tolerates 40 deg/s (its 50 deg swing to the mouth would take 1.5 s longer at 25) because no gravity
  // acts along it and its brake is stronger. approach_s 0.4 s: the speed falls to the minimum in the last
  // 2.4 deg; 0.35 s missed more, 0.5 s cost 3 s per task. The 6 deg/s minimum is above the velocity
  // estimate's noise (2.5 deg/s), so a joint near its target is never held still by noise.
  // The elbow's extensions are bounded less well: once the charge falls below the biceps' holding charge
  // the forearm sinks faster than a muscle with 0.1-0.3 s of delay can catch it (up to 39 deg/s from the
  // whole lock charge, elbow_ramp_fraction; 41 deg/s at the lock, with or without the bound, when the
  // ramp went to half of it); the settle watch and the slip correction put them right.
  double rotation_speed_limit_rad_s = 40.0 * kDeg;
  double elbow_speed_limit_rad_s = 25.0 * kDeg;
  double approach_s = 0.4;
  double approach_min_rad_s = 6.0 * kDeg;

  // Beyond the paper: a locked joint that drifts more than this from where it was locked has slipped
  // (the paper's largest error source, section 4); with slip_correction it is driven back before the
  // next joint moves.
  bool slip_correction = true;
  double slip_threshold_rad = 1.5 * kDeg;
  int max_corrections_per_joint = 2;
  // A locked elbow that slides down through its brake (gravity extends it) is caught at once: the biceps
  // gets the charge the forearm was locked with, the brake stays locked. The forearm's load at a flexed
  // elbow and low shoulder can exceed the brake's kinetic torque (0.75 x static), so once it starts to slide
  // it does not stop by itself, and the slip correction after the moving joint came too late: on the random
  // cohort (seed 1) 26 of 100 trials ended in an elbow slide over the supervisor's 10 deg.
  // The catch holds until the elbow's own activation takes over or a stop ends the movement, also between
  // movements (the tracker check, the wait for the next choice; not while the therapist has paused):
  // released at the movement's end, the forearm slid again in the next one (seed 1: R07 and R16, trial 5),
  // and an elbow sliding in the tracker check was not caught at all (seed 4: R04). Held only within the
  // movements and the tracker check, seeds 5 and 6 completed 90 and 95 of 100 trials (100 each held).
  bool elbow_slip_catch = true;
  // After the elbow locks, the biceps lets go of the forearm over this time instead of in one tick, the
  // brake locked (0 = at once, the paper), and a slide of elbow_release_catch_rad in it is caught: the
  // muscle still pulls, so the catch acts before the forearm has fallen its delay's worth. Let go in one
  // tick, the forearm on a brake that could not hold it fell 6 deg before the catch, whose charge then held
  // it (cohort seed 5, R18: every reach off target). With the release and the catch at 1.5 deg, seed 5's
  // R06 fell through its brake in every trial, as the charge passed the holding one; at 0.75 deg (the
  // encoder noise is about 0.5 deg) seeds 1-5 completed 100 of 100 trials each.
  // The release starts once the forearm has slid in the trial (elbow_release_after_a_slide): released at
  // every lock, the biceps of the tiring S5 (--fatigue-factor 3, 20 trials) saturated in 22 of 160
  // movements and 9 of 20 trials succeeded; releasing only after a slide, 5 and 15 of 20, with seeds 1-6
  // still completing 100 of 100 trials each (without any release: 1 and 18 of 20).
  double elbow_release_s = 1.0;
  double elbow_release_catch_rad = 0.75 * kDeg;
  bool elbow_release_after_a_slide = true;
  // With slip correction, a joint that ends the settle watch off target (more than slip_threshold_rad) after
  // its law locked it on target is corrected too, not only one that slipped that far from the lock: on the
  // random cohort (seed 1) 17 of 39 `off_target` movements were elbows that locked up to 1 deg past the
  // target and slid on by less than 1.5 deg.
  bool correct_settled_off = true;
  // The movement ends this long after its last joint locked, so a slide through a brake right after the
  // lock is seen (and corrected) within the movement that caused it.
  double settle_s = 0.6;  // per movement; bounds the time a persistent slip can cost; 0 = no watch

  // The shoulder stores, for the next activation's ramp, the mean charge of this many final samples
  // (shoulder_law.h: one sample, the paper's "current value", carries the RST's charge noise over).
  int shoulder_store_samples = 25;

  // Beyond the paper: trial-to-trial learning of the rotation's and elbow's start charges per task movement
  // (movement_learning.h). The onset is where the joint has moved 1 deg toward its target (5 x the encoder
  // noise); the charge is taken 10 samples (400 ms) before it, at least the time a joint takes from the
  // muscle's delay to 1 deg of motion: with 5 samples (200 ms) the learned start crept up from repetition to
  // repetition until the joint overshot (tst_movement_learning). The gain 0.7 gets most of the way in one
  // repetition and still averages the onset's noise over a few.
  bool learning = true;
  double learning_gain = 0.7;
  double onset_rad = 1.0 * kDeg;
  int onset_lag_samples = 10;
  double rotation_learned_ramp_s = 0.5;  // the rotation's ramp to a learned start, brake locked
};

// Which controller a trial runs: ours (the defaults above) or the paper's, with its printed constants.
enum class Controller { ReachStim, Paper };

// The paper's controllers (2.5.2-2.5.5) as printed: N1 = 69, c_r = 0.3 uC per sample, the last charge
// stored, no velocity lead, the 1 deg band, no speed bound, no slip correction, no settle watch. Two printed
// values contradict the paper itself, and the reading documented above (and in the README's "choices") is
// taken instead: N = 75, the "3 s" the text gives (150 samples are 6 s), and c_e = 0.067 uC per sample,
// because the printed 6.7 nAs (0.0067 uC) cannot move the elbow 20 deg within the paper's own 15 s time-out
// (tst_elbow_law_on_patient elbowTooSlowTimesOut), while the paper's elbow movements took seconds.
inline MotionConfig paperMotionConfig() {
  MotionConfig c;
  c.reference_hold_samples = 69;
  c.reference_transition_samples = 75;
  c.rotation_slope_uC = 0.3;
  c.elbow_slope_uC = 0.067;
  c.rotation_lead_s = 0.0;
  c.elbow_lead_s = 0.0;
  c.rotation_lock_band_rad = 0.0;
  c.elbow_lock_band_rad = 0.0;
  c.rotation_speed_limit_rad_s = 0.0;
  c.elbow_speed_limit_rad_s = 0.0;
  c.elbow_slip_catch = false;
  c.elbow_release_s = 0.0;
  c.shoulder_relaxes_to_zero = false;
  c.elbow_ramp_fraction = 0.5;  // 2.5.5: 50 % of the last intensity
  c.correct_settled_off = false;
  c.slip_correction = false;
  c.settle_s = 0.0;
  c.shoulder_store_samples = 1;
  c.learning = false;  // trial-to-trial learning is ours, beyond the paper
  return c;
}

inline MotionConfig motionConfigFor(Controller controller) {
  return controller == Controller::Paper ? paperMotionConfig() : MotionConfig{};
}

// "paper" or "reachstim" (the command line's --controller); nothing for any other name.
inline std::optional<Controller> controllerByName(std::string_view name) {
  if (name == "paper") {
    return Controller::Paper;
  }
  if (name == "reachstim") {
    return Controller::ReachStim;
  }
  return std::nullopt;
}

inline const char* controllerName(Controller controller) {
  return controller == Controller::Paper ? "paper" : "reachstim";
}

}  // namespace reachstim::motion
