#include "devices/sim/subject.h"

#include "devices/sim/muscle_channel.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>

namespace reachstim::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// One row of the cohort table (VIRTUAL_PATIENT.md section 4) plus the set-up values that table
// does not give (phi_f, tracker pose, deflection), which are engineering choices [A].
struct CohortRow {
  const char* name;
  Sex sex;
  double mass_kg, height_m;
  double shoulder_comp, elbow_comp;
  double tmax_dm, tmax_da, tmax_dp, tmax_bic;  // Nm
  double qth_dm, qsat_dm;                      // uC
  double delay_ms, tau1_ms, tau2_ms;
  double kx;
  double fit_min, t_fat_s, t_rec_s;
  double shoulder_damping;
  double brake_wear;
  double phi_f_deg;
  double shoulder_sag, elbow_sag, humeral_twist, shoulder_rise_m, wrist_droop;  // DeflectionParams
  double cam_yaw_deg, cam_tilt_deg, cam_roll_deg;  // camera looking back at the user
  double cam_x, cam_y, cam_z;
};

// Deflection values are tuned so the 12-pose calibration RMS spreads over the paper's 0.4-1.8 cm
// (Table 2): a well-fitted S1, looser straps and a floppier wrist in the others.
// Deviations from the first-draft table (docs/VIRTUAL_PATIENT.md section 4), each needed for the 1.5 Nm elbow
// brake to hold the forearm horizontal (S3, S5: 0.5 -> 0.6 / 0.7) and for the 5 Nm shoulder brake to hold the
// arm at 60 deg elevation (S5 shoulder 0.75 -> 0.8), since the draft's torques leave out the 1.3 kg
// exoskeleton; S2 and S4 delays 60 / 70 -> 120 ms: their light arms move faster, so with the draft's delays
// the identified ARX delay came out at 4 samples (paper: 6; we require 5-7 for every subject, from any set-up
// pose); the electromechanical delay is what sets it, so that is what we lengthened. Then S1, S3, S5
// shoulder / elbow 0.85 / 0.6, 0.80 / 0.6, 0.80 / 0.7 -> 0.90 / 0.8, 0.90 / 0.8, 0.92 / 0.85 (with the
// shoulder tissue 2.0 -> 1.5 Nm/rad, subject.h): paper 2.2's brakes "hold the arm in any posture when the
// stimulation is switched off" under a "slight under-compensation", so the arm's load must stay below what
// a brake stops a moving arm with (kinetic, 0.75 of static), not only at its static limit (docs/SAFETY.md).
// clang-format off
constexpr CohortRow kCohort[] = {
//  name  sex           kg  m     comp sh/el  Tmax DM DA  DP   BIC  Qth  Qsat Td   tau1 tau2 kx     mu_min Tfat Trec B_sh wear
//  phi_f sag     elbow_sag twist  rise   droop  cam yaw tilt roll x     y     z
  {"S1", Sex::Male,   80, 1.82, 0.90, 0.8, 9,  5,   4,   7,   2.0, 9,   80,  60,  60,  +0.25, 0.30,  90, 150, 1.0, 1.0,
   20,   0.0006, 0.00078, 0.005, 0.003, 0.15,  -6,  18,  0,  1.10, 0.10, 0.35},
  {"S2", Sex::Female, 60, 1.65, 0.95, 0.8, 5,  3,   2.5, 4,   1.2, 6,   120, 50,  50,  -0.15, 0.40, 150, 120, 0.6, 1.0,
   25,   0.0015, 0.00195, 0.010, 0.008, 0.45,   4,  22,  2,  1.00, 0.25, 0.30},
  {"S3", Sex::Male,   70, 1.75, 0.90, 0.8, 8,  4,   4,   6,   2.5, 10,  100, 70,  60,  +0.40, 0.25,  60, 200, 1.2, 0.9,
   15,   0.0020, 0.00260, 0.010, 0.010, 0.45,  -3,  15, -1,  1.20, 0.05, 0.40},
  {"S4", Sex::Female, 68, 1.70, 0.90, 0.7, 6,  3.5, 3,   5,   1.6, 7,   120, 60,  50,  -0.30, 0.35, 120, 150, 0.8, 1.1,
   30,   0.0012, 0.00156, 0.010, 0.006, 0.40,   8,  20,  1,  1.05, 0.20, 0.32},
  {"S5", Sex::Male,   90, 1.86, 0.92, 0.85, 12, 6,   5,   10,  3.0, 12,  90,  80,  70,  +0.10, 0.20,  45, 240, 1.5, 0.85,
   18,   0.0015, 0.00195, 0.010, 0.008, 0.48,  -8,  25, -2,  1.15, 0.00, 0.45},
};
// clang-format on

// Smoothstep inverse by bisection: the recruitment x in [0, 1] that gives fraction r.
double inverseRecruitment(double r) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (recruitmentCurve(mid) < r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Muscle defaults of VIRTUAL_PATIENT.md section 4: coupling vectors, torque-angle optima [A],
// DA/DP thresholds 0.9x and biceps 0.75x / 0.78x of the medial deltoid's (S0 ratios 1.8/2.0, 1.5/2.0).
void setMuscles(SubjectParams& s, const CohortRow& r) {
  auto& bic = s.muscles[index(Muscle::Biceps)];
  auto& da = s.muscles[index(Muscle::DeltoidAnterior)];
  auto& dp = s.muscles[index(Muscle::DeltoidPosterior)];
  auto& dm = s.muscles[index(Muscle::DeltoidMedial)];
  dm = {r.qth_dm, r.qsat_dm, r.tmax_dm, Joint::ShoulderElevation, 1.0, 1.2, {1.0, r.kx, 0.0}, 0, 0, 0};
  da = {0.9 * r.qth_dm,
        0.9 * r.qsat_dm,
        r.tmax_da,
        Joint::ShoulderRotation,
        0.0,
        1.2,
        {0.35, 1.0, 0.0},
        0,
        0,
        0};
  dp = {0.9 * r.qth_dm,
        0.9 * r.qsat_dm,
        r.tmax_dp,
        Joint::ShoulderRotation,
        0.3,
        1.2,
        {0.2, -1.0, 0.0},
        0,
        0,
        0};
  // Biceps moment arm peaks near 80-90 deg flexion (Murray et al. 1995 [R], VIRTUAL_PATIENT.md 1.5).
  bic = {0.75 * r.qth_dm, 0.78 * r.qsat_dm, r.tmax_bic, Joint::Elbow, 1.4, 1.2, {0.25, 0.0, 1.0}, 0, 0, 0};
  for (auto& m : s.muscles) {
    m.fitness_min = r.fit_min;
    m.fatigue_time_s = r.t_fat_s;
    m.recovery_time_s = r.t_rec_s;
  }
}

SubjectParams fromRow(const CohortRow& r, std::uint64_t seed) {
  SubjectParams s;
  s.name = r.name;
  s.sex = r.sex;
  s.body_mass_kg = r.mass_kg;
  s.height_m = r.height_m;
  // Segment lengths from height (Drillis & Contini via Winter: upper arm 0.186 H, forearm 0.146 H,
  // hand 0.108 H; VIRTUAL_PATIENT.md 2.1). The hand marker sits 40 % along the hand [A].
  s.upper_arm_length_m = 0.186 * r.height_m;
  s.forearm_length_m = (0.146 + 0.4 * 0.108) * r.height_m;
  s.humeral_rotation_rad = r.phi_f_deg * kDeg;
  s.shoulder_compensation = r.shoulder_comp;
  s.elbow_compensation = r.elbow_comp;
  s.passive_damping[index(Joint::ShoulderElevation)] = r.shoulder_damping;
  s.brake_holding_Nm = {5.0 * r.brake_wear, 2.5 * r.brake_wear, 1.5 * r.brake_wear};
  s.stimulator_latency_s = 0.020;
  s.pure_delay_s = r.delay_ms / 1000.0;
  s.activation_tau1_s = r.tau1_ms / 1000.0;
  s.activation_tau2_s = r.tau2_ms / 1000.0;
  s.crosstalk_kx = r.kx;
  setMuscles(s, r);
  s.deflection = {r.shoulder_sag,    r.elbow_sag,   r.humeral_twist,
                  r.shoulder_rise_m, r.wrist_droop, 0.4 * 0.108 * r.height_m};
  // Camera ~1.1 m in front of the shoulder looking back at the user: R_k = Rz(-90 + yaw) Rx(90 + tilt)
  // maps the camera's optical axis z_k onto -x_g tilted down (see tracker_model.h).
  s.tracker_euler_rad = {(-90.0 + r.cam_yaw_deg) * kDeg, r.cam_roll_deg * kDeg,
                         (90.0 + r.cam_tilt_deg) * kDeg};
  s.tracker_translation_m = {r.cam_x, r.cam_y, r.cam_z};
  // The play inside the shells and the camera's depth error: from a stream of their own, so the cohort
  // table's draws (randomCohort) stay what they were.
  std::mt19937_64 fit(seed ^ 0x5eedf17ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(fit); };
  s.deflection.play_rad = {between(kPlayMinDeg, kPlayMaxDeg) * kDeg,
                           between(kRotationPlayMinDeg, kRotationPlayMaxDeg) * kDeg,
                           between(kPlayMinDeg, kPlayMaxDeg) * kDeg};
  s.sensors.tracker_depth_scale_error = between(-kDepthScaleErrorMax, kDepthScaleErrorMax);
  s.seed = seed;
  finalizeSubject(s);
  return s;
}

}  // namespace

void finalizeSubject(SubjectParams& s) {
  for (Muscle m : kAllMuscles) {
    const MuscleParams& p = s.muscles[index(m)];
    const double span = p.recruitment_saturation_uC - p.recruitment_threshold_uC;
    // Motion onset: the evoked torque on the muscle's main joint first beats the bearing friction.
    const double main = std::abs(p.coupling[index(p.length_joint)]);
    const double friction = s.bearing_friction_Nm[index(p.length_joint)];
    const double onset = std::clamp(friction / std::max(1e-6, p.max_torque_Nm * main), 0.0, 1.0);
    s.motion_threshold_uC[index(m)] = p.recruitment_threshold_uC + span * inverseRecruitment(onset);
    // Comfort limit [A]: surface NMES becomes uncomfortable near full recruitment; we take 90 % of
    // the way from threshold to saturation as the subject's maximum tolerated charge.
    s.max_tolerated_uC[index(m)] = p.recruitment_threshold_uC + 0.9 * span;
  }
}

SubjectParams nominalSubject() {
  CohortRow s0 = kCohort[0];
  s0.name = "S0";
  s0.mass_kg = 75;
  s0.height_m = 1.78;
  s0.tmax_dm = 8;
  s0.tmax_da = 4;
  s0.tmax_dp = 4;
  s0.tmax_bic = 6;
  return fromRow(s0, 0);
}

Result<SubjectParams> subjectPreset(std::string_view name) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  for (std::size_t i = 0; i < std::size(kCohort); ++i) {
    if (upper == kCohort[i].name) {
      return fromRow(kCohort[i], 1000 + i);
    }
  }
  return Error{"unknown subject '" + std::string(name) + "' (choose S1, S2, S3, S4 or S5)"};
}

std::vector<SubjectParams> cohortS1toS5() {
  std::vector<SubjectParams> all;
  for (std::size_t i = 0; i < std::size(kCohort); ++i) {
    all.push_back(fromRow(kCohort[i], 1000 + i));
  }
  return all;
}

std::vector<SubjectParams> randomCohort(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  auto uni = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0));
  };
  std::vector<SubjectParams> out;
  for (int i = 0; i < count; ++i) {
    CohortRow r = kCohort[0];
    char label[16];
    std::snprintf(label, sizeof label, "R%0*d", count > 99 ? 3 : 2, i + 1);
    const std::string name = label;
    r.name = name.c_str();
    r.sex = uni(0, 1) < 0.5 ? Sex::Male : Sex::Female;
    r.mass_kg = uni(55, 95);
    r.height_m = uni(1.60, 1.90);
    // The draft's ranges are 0.70-1.0 / 0.4-0.9; we keep a slight under-compensation (< 0.95) and an
    // elbow share the 1.5 Nm brake can hold (>= 0.55).
    r.shoulder_comp = uni(0.78, 0.95);
    r.elbow_comp = uni(0.55, 0.9);
    r.tmax_dm = uni(4, 12);
    r.tmax_da = uni(2, 7);
    r.tmax_dp = uni(2, 7);
    r.tmax_bic = uni(3, 12);
    r.qth_dm = uni(1, 4);
    r.qsat_dm = r.qth_dm * uni(3, 5);
    r.delay_ms = uni(60, 110);
    r.tau1_ms = uni(45, 85);
    r.tau2_ms = uni(45, 85);
    r.kx = uni(-0.4, 0.4);
    r.fit_min = uni(0.2, 0.4);
    r.t_fat_s = uni(40, 150);
    r.t_rec_s = uni(100, 250);
    r.shoulder_damping = uni(0.3, 1.5);
    r.brake_wear = uni(0.8, 1.1);
    r.phi_f_deg = uni(10, 30);
    r.shoulder_sag = uni(0.0005, 0.003);
    r.elbow_sag = 1.3 * r.shoulder_sag;
    r.humeral_twist = uni(0.002, 0.012);
    r.wrist_droop = uni(0.05, 0.35);
    r.shoulder_rise_m = uni(0.0, 0.015);
    r.cam_yaw_deg = uni(-10, 10);
    r.cam_tilt_deg = uni(12, 28);
    r.cam_roll_deg = uni(-3, 3);
    r.cam_x = uni(0.95, 1.25);
    r.cam_y = uni(-0.05, 0.3);
    r.cam_z = uni(0.25, 0.5);
    SubjectParams s = fromRow(r, seed * 7919 + static_cast<std::uint64_t>(i));
    s.name = name;
    out.push_back(s);
  }
  return out;
}

Result<SubjectParams> subjectByName(std::string_view name) {
  constexpr std::string_view kRandom = "random:";
  if (name.substr(0, kRandom.size()) != kRandom) {
    auto preset = subjectPreset(name);
    if (!preset) {
      return Error{"unknown subject '" + std::string(name) + "' (choose S1, S2, S3, S4, S5 or random:SEED)"};
    }
    return preset;
  }
  const std::string_view digits = name.substr(kRandom.size());
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    return Error{"subject '" + std::string(name) +
                 "': random:SEED needs a non-negative whole number as SEED"};
  }
  SubjectParams subject = randomCohort(seed, 1).front();
  subject.name = std::string(name);
  return subject;
}

}  // namespace reachstim::sim
