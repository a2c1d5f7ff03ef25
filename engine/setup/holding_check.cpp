#include "engine/setup/holding_check.h"

#include <cmath>
#include <cstdio>

namespace reachstim::setup {

void HoldingCheck::start(const BrakeArray& watched) {
  watched_ = watched;
  state_ = State::Watching;
  anchored_ = false;
  heldTicks_ = 0;
  slidJoint_ = Joint::ShoulderElevation;
  slid_rad_ = 0.0;
}

HoldingCheck::State HoldingCheck::step(const SensorFrame& frame) {
  if (state_ != State::Watching) {
    return state_;
  }
  bool valid = frame.angles_valid;
  for (double a : frame.angles) {
    valid = valid && std::isfinite(a);
  }
  if (!valid) {
    return state_;
  }
  if (!anchored_) {
    letGo_ = frame.angles;
    anchored_ = true;
  }
  for (Joint j : kAllJoints) {
    if (!watched_[index(j)]) {
      continue;
    }
    const double moved = std::abs(frame.angles[index(j)] - letGo_[index(j)]);
    if (moved > slid_rad_) {
      slid_rad_ = moved;
      slidJoint_ = j;
    }
  }
  ++heldTicks_;
  if (slid_rad_ > config_.slide_limit_rad) {
    state_ = State::Slid;
  } else if (heldTicks_ * kSamplePeriod >= config_.watch_s - 1e-9) {
    state_ = State::Held;
  }
  return state_;
}

std::string cannotHoldMessage(const std::string& where, Joint joint, double slid_rad) {
  constexpr const char* kJointWords[] = {"shoulder elevation", "shoulder rotation", "elbow"};
  char text[200];
  std::snprintf(text, sizeof text,
                "the brakes cannot hold the arm %s: the %s slid %.1f deg through its locked brake",
                where.c_str(), kJointWords[index(joint)], slid_rad * 180.0 / M_PI);
  return text;
}

std::string teachCannotHoldMessage(const std::string& pose, Joint joint, double slid_rad) {
  return cannotHoldMessage("at the " + pose + " pose", joint, slid_rad) +
         " once it was let go. The arm was taken back; choose a lower pose or adjust the exoskeleton's "
         "weight "
         "support, then teach it again";
}

}  // namespace reachstim::setup
