#include "engine/setup/threshold_procedure.h"

#include <algorithm>
#include <cmath>

namespace reachstim::setup {

namespace {
constexpr int kSettleTicks = 5;  // 0.2 s: the coil engages in 30 ms, the joint stops within a few ticks
}  // namespace

Joint jointOf(Muscle m) {
  switch (m) {
    case Muscle::Biceps:
      return Joint::Elbow;
    case Muscle::DeltoidAnterior:
    case Muscle::DeltoidPosterior:
      return Joint::ShoulderRotation;
    case Muscle::DeltoidMedial:
      return Joint::ShoulderElevation;
  }
  return Joint::ShoulderElevation;
}

void ThresholdProcedure::start(Muscle m) {
  muscle_ = m;
  charge_ = 0.0;
  started_ = false;
  holding_ = false;
  thresholdFound_[index(m)] = false;
  maximumFound_[index(m)] = false;
  brakeLimited_[index(m)] = false;
  state_ = State::Ramping;
}

void ThresholdProcedure::motionVisible() {
  if (state_ != State::Ramping) {
    return;
  }
  result_[index(muscle_)].threshold_uC = charge_;
  thresholdFound_[index(muscle_)] = true;
}

void ThresholdProcedure::maximumTolerated() {
  if (state_ != State::Ramping) {
    return;
  }
  result_[index(muscle_)].max_uC = charge_;
  maximumFound_[index(muscle_)] = true;
  if (!thresholdFound_[index(muscle_)]) {
    result_[index(muscle_)].threshold_uC = 0.0;  // no visible onset below the maximum
  }
  state_ = State::Idle;
  charge_ = 0.0;
}

void ThresholdProcedure::stop() {
  state_ = State::Stopped;
  charge_ = 0.0;
}

bool ThresholdProcedure::complete() const {
  const bool allMaxima = std::all_of(maximumFound_.begin(), maximumFound_.end(), [](bool b) { return b; });
  const auto& dm = result_[index(Muscle::DeltoidMedial)];
  return allMaxima && thresholdFound_[index(Muscle::DeltoidMedial)] && dm.max_uC > dm.threshold_uC;
}

ActuatorCommand ThresholdProcedure::step(const SensorFrame& frame) {
  ActuatorCommand command = ActuatorCommand::safe();
  if (state_ != State::Ramping) {
    return command;
  }
  const std::size_t joint = index(jointOf(muscle_));
  const auto j = static_cast<Eigen::Index>(joint);
  const double angle = frame.angles[joint];
  if (!started_) {
    startAngle_ = angle;
    started_ = true;
  }
  if (holding_ && ++ticksHolding_ <= kSettleTicks) {
    lockAngle_ = angle;  // the brake engages and stops the joint: measure slip from where it came to rest
  }
  if (holding_ && std::abs(angle - lockAngle_) >= config_.slip_limit_rad) {
    brakeLimited_[index(muscle_)] = true;  // more charge would push the joint through its brake
    maximumTolerated();
    return command;
  }
  // Latches: once locked the brake stays locked for the rest of this muscle's ramp.
  if (!holding_ && (std::abs(angle - startAngle_) >= config_.hold_after_rad ||
                    angle <= config_.range.lower[j] + config_.range_margin_rad ||
                    angle >= config_.range.upper[j] - config_.range_margin_rad)) {
    holding_ = true;
    lockAngle_ = angle;
    ticksHolding_ = 0;
  }
  charge_ = std::min(charge_ + config_.ramp_uC_per_s * kSamplePeriod, config_.search_limit_uC);
  command.charge_uC[index(muscle_)] = charge_;
  command.brakes_lock[joint] = holding_;
  return command;
}

}  // namespace reachstim::setup
