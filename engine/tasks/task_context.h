#pragma once
// What a task needs from the session to resolve its targets: the taught poses (paper 2.6, teach-in)
// and the tracked objects' positions, already transformed into the global frame by the caller.

#include "engine/common/arm.h"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <string>

namespace reachstim::tasks {

struct TaskContext {
  std::map<std::string, JointArray, std::less<>> poses;         // name -> (theta_u, phi_u, theta_f), rad
  std::map<std::string, Eigen::Vector3d, std::less<>> objects;  // name -> position, global frame, m
};

}  // namespace reachstim::tasks
