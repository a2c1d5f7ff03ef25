#include "app/bedside/placement_brakes.h"

#include <algorithm>

namespace reachstim::bedside {

void PlacementBrakes::release(double now_s) {
  released_ = true;
  timedOut_ = false;
  since_s_ = now_s;
}

void PlacementBrakes::lock() {
  released_ = false;
}

bool PlacementBrakes::step(double now_s, ActuatorCommand& command) {
  if (!released_) {
    return false;
  }
  if (now_s - since_s_ >= kTimeout_s - 1e-9) {
    released_ = false;
    timedOut_ = true;
    return false;
  }
  command = ActuatorCommand::safe();
  command.brakes_lock = {false, false, false};
  return true;
}

double PlacementBrakes::remaining_s(double now_s) const {
  return released_ ? std::max(0.0, kTimeout_s - (now_s - since_s_)) : 0.0;
}

}  // namespace reachstim::bedside
