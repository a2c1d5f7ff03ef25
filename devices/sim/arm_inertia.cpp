#include "devices/sim/arm_inertia.h"

#include <cmath>

namespace reachstim::sim {
namespace {

constexpr double kGravity = 9.81;

// Parallel-axis combination of two bodies on the same axis.
SegmentInertia combine(const SegmentInertia& a, const SegmentInertia& b) {
  SegmentInertia c;
  c.mass_kg = a.mass_kg + b.mass_kg;
  c.com_m = (a.mass_kg * a.com_m + b.mass_kg * b.com_m) / c.mass_kg;
  const double da = a.com_m - c.com_m, db = b.com_m - c.com_m;
  c.inertia_transverse =
      a.inertia_transverse + a.mass_kg * da * da + b.inertia_transverse + b.mass_kg * db * db;
  c.inertia_axial = a.inertia_axial + b.inertia_axial;
  return c;
}

SegmentInertia rod(double mass_kg, double com_m, double length_m, double radius_m) {
  return {mass_kg, com_m, mass_kg * length_m * length_m / 12.0, 0.5 * mass_kg * radius_m * radius_m};
}

}  // namespace

ArmInertia armInertia(const SubjectParams& s) {
  // de Leva (1996) female/male mass-fraction ratios: upper arm 0.0255/0.0271, forearm+hand
  // (0.0138+0.0056)/(0.0162+0.0061) (VIRTUAL_PATIENT.md 2.1).
  const bool female = s.sex == Sex::Female;
  const double upper_scale = female ? 0.0255 / 0.0271 : 1.0;
  const double fore_scale = female ? 0.0194 / 0.0223 : 1.0;
  const double h = s.height_m;
  const double upper_len = s.upper_arm_length_m, fore_len = 0.146 * h;

  ArmInertia a;
  // Winter Table 4.1: upper arm 0.028 M, COM 0.436 L, Rg 0.322 L; forearm+hand 0.022 M, COM 0.682 of
  // the elbow-wrist length, Rg(COM) 0.468 of it [R, as quoted in docs/VIRTUAL_PATIENT.md]. Axial radii 4.5
  // / 3.5 cm [A].
  const double mu = 0.028 * upper_scale * s.body_mass_kg;
  a.upper_human = {mu, 0.436 * upper_len, mu * std::pow(0.322 * upper_len, 2), 0.5 * mu * 0.045 * 0.045};
  const double mf = 0.022 * fore_scale * s.body_mass_kg;
  a.fore_human = {mf, 0.682 * fore_len, mf * std::pow(0.468 * fore_len, 2), 0.5 * mf * 0.035 * 0.035};

  // Exoskeleton shells (VIRTUAL_PATIENT.md section 4 "exoskeleton"), 0.30 m and 0.25 m rods [A].
  a.upper = combine(a.upper_human, rod(s.exo_upper_mass_kg, s.exo_upper_com_m, 0.30, 0.06));
  a.fore = combine(a.fore_human, rod(s.exo_fore_mass_kg, s.exo_fore_com_m, 0.25, 0.05));
  return a;
}

JointArray gravityTorque(const SegmentInertia& upper, const SegmentInertia& fore, const SubjectParams& s,
                         const JointArray& q) {
  // Potential V = g (m_u z_u + m_f z_f) with, from equation (1) (the z row of R is (sin th, 0, cos th)):
  //   z_u = -c_u cos(tu),  z_f = -(l_u cos(tu) + c_f (cos(tu) cos(tf) - sin(tu) sin(tf) cos(phi_f))).
  // Torques are -dV/dq; the horizontal rotation axis is vertical, so gravity has no torque on it.
  const double tu = q[index(Joint::ShoulderElevation)], tf = q[index(Joint::Elbow)];
  const double cpf = std::cos(s.humeral_rotation_rad);
  const double su = std::sin(tu), cu = std::cos(tu), sf = std::sin(tf), cf = std::cos(tf);
  const double lu = s.upper_arm_length_m;
  JointArray tau{};
  tau[index(Joint::ShoulderElevation)] =
      -kGravity *
      (upper.mass_kg * upper.com_m * su + fore.mass_kg * (lu * su + fore.com_m * (su * cf + cu * sf * cpf)));
  tau[index(Joint::ShoulderRotation)] = 0.0;
  tau[index(Joint::Elbow)] = -kGravity * fore.mass_kg * fore.com_m * (cu * sf + su * cf * cpf);
  return tau;
}

}  // namespace reachstim::sim
