#pragma once
// The vocabulary every layer shares: the exoskeleton's three joints and the four stimulated muscles
// (paper Table 1). Units inside ReachStim: metres, radians, seconds, pulse charge in microcoulombs.

#include <array>
#include <cstddef>
#include <string_view>

namespace reachstim {

// Exoskeleton degrees of freedom (paper section 2.2). Index order is used in every array below.
enum class Joint : std::size_t {
  ShoulderElevation = 0,  // theta_u: shoulder flexion/extension
  ShoulderRotation = 1,   // phi_u: shoulder horizontal rotation
  Elbow = 2,              // theta_f: elbow flexion/extension
};
inline constexpr std::size_t kJointCount = 3;

// Stimulation channels (paper Table 1), in channel order 1..4.
enum class Muscle : std::size_t {
  Biceps = 0,            // elbow flexion
  DeltoidAnterior = 1,   // +phi_u (inward horizontal rotation)
  DeltoidPosterior = 2,  // -phi_u (outward horizontal rotation)
  DeltoidMedial = 3,     // theta_u (shoulder extension / elevation)
};
inline constexpr std::size_t kMuscleCount = 4;

using JointArray = std::array<double, kJointCount>;
using MuscleArray = std::array<double, kMuscleCount>;
using BrakeArray = std::array<bool, kJointCount>;  // true = locked

constexpr std::size_t index(Joint j) {
  return static_cast<std::size_t>(j);
}
constexpr std::size_t index(Muscle m) {
  return static_cast<std::size_t>(m);
}

// Names used in files (CSV columns, JSON keys); they are part of the file contracts.
constexpr std::string_view name(Joint j) {
  constexpr std::array<std::string_view, kJointCount> names{"theta_u", "phi_u", "theta_f"};
  return names[index(j)];
}
constexpr std::string_view name(Muscle m) {
  constexpr std::array<std::string_view, kMuscleCount> names{"biceps", "deltoid_ant", "deltoid_post",
                                                             "deltoid_med"};
  return names[index(m)];
}

constexpr std::array<Joint, kJointCount> kAllJoints{Joint::ShoulderElevation, Joint::ShoulderRotation,
                                                    Joint::Elbow};
constexpr std::array<Muscle, kMuscleCount> kAllMuscles{Muscle::Biceps, Muscle::DeltoidAnterior,
                                                       Muscle::DeltoidPosterior, Muscle::DeltoidMedial};

inline constexpr double kSamplePeriod = 0.04;  // s; 25 Hz, the stimulation and control rate (paper 2.3)
inline constexpr double kSampleRate = 25.0;    // Hz

}  // namespace reachstim
