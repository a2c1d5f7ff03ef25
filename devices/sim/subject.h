#pragma once
// A simulated subject: every parameter of the virtual patient (body, exoskeleton fit, muscles,
// brakes, sensors) plus the "truth" a calibration should recover. Presets S1-S5 follow the cohort
// table in VIRTUAL_PATIENT.md section 4; randomCohort() samples the same ranges with a fixed seed.
// Plain values, no Qt; copied freely before a simulation starts.

#include "engine/common/arm.h"
#include "engine/common/result.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace reachstim::sim {

enum class Sex { Male, Female };

// The ranges of the arm's play inside the shells and of the camera's depth calibration error
// (VIRTUAL_PATIENT.md 4.2); every subject draws its values from its own seed, every session its depth error.
inline constexpr double kPlayMinDeg = 1.0, kPlayMaxDeg = 2.5;  // theta_u and theta_f
inline constexpr double kRotationPlayMinDeg = 0.5, kRotationPlayMaxDeg = 2.0;
inline constexpr double kDepthScaleErrorMax = 0.02;  // +- this fraction of the depth

// One stimulated muscle (VIRTUAL_PATIENT.md section 4, steps 2-5).
struct MuscleParams {
  double recruitment_threshold_uC = 2.0;          // Q_th: first fibres recruited
  double recruitment_saturation_uC = 9.0;         // Q_sat: all fibres recruited
  double max_torque_Nm = 8.0;                     // T_max at the optimum angle, unfatigued
  Joint length_joint = Joint::ShoulderElevation;  // joint whose angle sets the torque-angle factor
  double optimum_angle_rad = 1.0;                 // f_theta = exp(-((q - q_opt) / width)^2)
  double angle_width_rad = 1.2;
  JointArray coupling{1.0, 0.0, 0.0};  // joint torque per Nm of muscle torque (sign = direction)
  double fitness_min = 0.3;            // Riener/Veltink fitness model
  double fatigue_time_s = 90.0;
  double recovery_time_s = 150.0;
};

// Compliance the rigid model of equation (1) does not know; it only shows in the tracker.
struct DeflectionParams {
  double shoulder_sag_rad_per_Nm = 0.0015;  // hidden elevation under the arm's gravity torque
  double elbow_sag_rad_per_Nm = 0.002;      // hidden elbow extension under the forearm's torque
  double humeral_twist_rad_per_Nm = 0.008;  // the locked humeral rotation phi_f gives under torsion
  double shoulder_rise_m = 0.01;            // shoulder centre rises by this at 90 deg elevation
  double wrist_droop_rad = 0.2;             // the relaxed hand hangs at the wrist by this much
                                            // when the forearm is horizontal (scaled by sin)
  double marker_from_wrist_m = 0.075;       // where the hand marker sits beyond the wrist
  // The arm moving inside the shells (VIRTUAL_PATIENT.md 4.2): the soft tissue between arm and shell has
  // play; a joint's load pushes the arm to one side of it, by play x tanh(load / play_onset_Nm).
  JointArray play_rad{0.0, 0.0, 0.0};  // per joint: theta_u, phi_u, theta_f
  double play_onset_Nm = 0.5;          // the load that takes up most (76 %) of the play
  // During the set-up the therapist's hands carry this share of the arm's weight (paper section 4: the
  // calibration poses are placed by hand, with no loading of the exoskeleton by the arm's weight).
  double hands_carry_share = 1.0;
};

struct SensorParams {
  double encoder_noise_rad = 0.2 * 3.14159265358979 / 180.0;  // RMS (assignment: 0.2 deg)
  double encoder_step_rad = 0.1 * 3.14159265358979 / 180.0;   // quantisation (0.1 deg)
  double tracker_rate_hz = 30.0;                              // Kinect v1 frame rate
  double tracker_latency_s = 0.05;                            // ~1.5 frames
  double tracker_noise_lateral_m = 0.0025;                    // per camera axis x/y
  double tracker_noise_depth_m = 0.004;                       // along the optical axis
  double tracker_dropout_start = 0.01;                        // P(a dropout begins) per frame
  double tracker_dropout_continue = 0.7;                      // P(it continues) per frame
  // The camera's own depth calibration is off by this fraction this session (VIRTUAL_PATIENT.md 4.2): the
  // measured depth is (1 + e) times the true one, which no rigid transform of the 12-pose fit can undo.
  double tracker_depth_scale_error = 0.0;
};

struct SubjectParams {
  std::string name = "S0";
  Sex sex = Sex::Male;
  double body_mass_kg = 75.0;
  double height_m = 1.78;

  // Geometry as equation (1) sees it: shoulder centre to elbow axis, elbow axis to hand marker.
  double upper_arm_length_m = 0.331;
  double forearm_length_m = 0.33;
  double humeral_rotation_rad = 0.35;  // phi_f, fixed by the exoskeleton set-up

  // Exoskeleton (paper 2.2; VIRTUAL_PATIENT.md section 4 "exoskeleton", "gravity comp.").
  double shoulder_compensation = 0.85;  // spring torque / gravity torque on theta_u
  double elbow_compensation = 0.6;      // elastic band torque / gravity torque on theta_f
  double exo_upper_mass_kg = 0.8;       // upper-arm shell, centre 0.15 m from the shoulder
  double exo_upper_com_m = 0.15;
  double exo_fore_mass_kg = 0.5;  // forearm shell, centre 0.12 m from the elbow
  double exo_fore_com_m = 0.12;
  // Bearing viscous friction 0.3 Nm s/rad (docs/VIRTUAL_PATIENT.md section 4); on elevation plus ~0.9 from
  // the spring rope, pulley and linear guide [A], which also makes the unsupported arm sink at a slow pace.
  JointArray exo_damping{1.2, 0.3, 0.3};
  JointArray bearing_friction_Nm{0.3, 0.3, 0.3};
  JointArray brake_holding_Nm{5.0, 2.5, 1.5};  // static holding torque (already times wear)
  double brake_kinetic_ratio = 0.75;           // kinetic / static (VIRTUAL_PATIENT.md 3.2)
  double brake_engage_s = 0.030;
  double brake_release_s = 0.045;

  // Passive tissue: tau = -K (q - rest) - B qdot (VIRTUAL_PATIENT.md 2.2 and section 4). The shoulder's
  // 1.5 Nm/rad (was 2.0): a linear spring from 9 deg overstates the relaxed shoulder at high elevation,
  // where 2.0 alone pulled 3 Nm, more than a worn 5 Nm brake stops a moving arm with (docs/SAFETY.md);
  // 1.0 would hold better but makes the identified ARX delay 4 samples on every subject (paper: 6).
  JointArray passive_stiffness{1.5, 1.0, 0.5};
  JointArray passive_rest_rad{0.15, 0.2, 1.3};
  JointArray passive_damping{1.0, 0.6, 0.3};

  // Muscles, indexed by Muscle; shared timing (section 4 step 1 and 3).
  std::array<MuscleParams, kMuscleCount> muscles{};
  double stimulator_latency_s = 0.020;  // RehaStim2 10-24 ms
  double pure_delay_s = 0.080;          // electromechanical delay + transport
  double activation_tau1_s = 0.060;
  double activation_tau2_s = 0.060;
  double crosstalk_kx = 0.25;  // medial deltoid torque share on phi_u (section 1.6)

  DeflectionParams deflection{};
  SensorParams sensors{};

  // Tracker pose in the global frame (equation (3): p_g = R_k(phi, theta, psi) p_k + t_k).
  Eigen::Vector3d tracker_euler_rad{-1.6581, 0.0, 1.9199};  // Z-Y-X: phi, theta, psi
  Eigen::Vector3d tracker_translation_m{1.10, 0.15, 0.35};

  // Truth for set-up procedures (filled by finalizeSubject()).
  MuscleArray motion_threshold_uC{};  // charge at which the joint starts to move
  MuscleArray max_tolerated_uC{};     // comfort limit (chosen: 90 % of the way to saturation)

  std::uint64_t seed = 1;  // noise generators
};

// Derives the dependent fields (muscle defaults, thresholds, comfort limits, segment lengths from
// height). Call after changing body or muscle parameters. Any thread; not real-time safe.
void finalizeSubject(SubjectParams& subject);

// The nominal subject S0 of VIRTUAL_PATIENT.md section 4. Any thread; not real-time safe.
SubjectParams nominalSubject();
// "S1".."S5" (case-insensitive); an error names the valid choices. Any thread; not real-time safe.
Result<SubjectParams> subjectPreset(std::string_view name);
// All five presets in order. Any thread; not real-time safe.
std::vector<SubjectParams> cohortS1toS5();
// `count` subjects sampled uniformly inside the cohort ranges, reproducible from `seed`, named R01, R02, ...
// (three digits when count > 99). Subject i is the same person for every count >= i. Any thread; not
// real-time safe.
std::vector<SubjectParams> randomCohort(std::uint64_t seed, int count);
// subjectPreset(name), or for "random:SEED" (SEED a non-negative whole number) subject 1 of
// randomCohort(SEED, 1), named "random:SEED": R01 of the cohort drawn with SEED. An error names the valid
// choices. Any thread; not real-time safe.
Result<SubjectParams> subjectByName(std::string_view name);

}  // namespace reachstim::sim
