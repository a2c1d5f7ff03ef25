// The table in front of the virtual patient: where the task objects stand, and how its camera sees them.

#include "devices/sim/tracker_model.h"
#include "devices/sim/virtual_patient.h"

#include <cmath>
#include <random>

namespace reachstim::sim {

namespace {

// Global frame: shoulder origin, x forward, y inward, z up; the table top about 0.25 m below the shoulder.
struct TableObject {
  const char* name;
  Eigen::Vector3d position;
};
const TableObject kTable[] = {
    {"cup", {0.40, 0.06, -0.24}},          {"alarm_button", {0.38, 0.16, -0.26}},
    {"item", {0.40, -0.02, -0.24}},         // move_object: picked up here ...
    {"target_spot", {0.36, -0.10, -0.24}},  // ... and put down here
    {"body_spot", {0.34, 0.20, -0.27}},     // a marker on the lap, in front of the body
};

const TableObject* find(const std::string& name) {
  for (const auto& object : kTable) {
    if (name == object.name) {
      return &object;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<Eigen::Vector3d> VirtualPatient::locateObjects(const std::vector<std::string>& names,
                                                           std::uint64_t seed) const {
  const Eigen::Matrix3d rotation = trackerRotation(subject_.tracker_euler_rad);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> placement(-0.02, 0.02);  // put down again within +-2 cm
  std::normal_distribution<double> cameraNoise(0.0, subject_.sensors.tracker_noise_lateral_m);
  std::vector<Eigen::Vector3d> seen;
  for (const auto& name : names) {
    const TableObject* object = find(name);
    Eigen::Vector3d where = object ? object->position : Eigen::Vector3d::Constant(std::nan(""));
    where.x() += placement(rng);
    where.y() += placement(rng);
    // Inverse of equation (3): the marker in the camera's own frame.
    Eigen::Vector3d inCamera = rotation.transpose() * (where - subject_.tracker_translation_m);
    for (int i = 0; i < 3; ++i) {
      inCamera[i] += cameraNoise(rng);
    }
    seen.push_back(inCamera);
  }
  return seen;
}

}  // namespace reachstim::sim
