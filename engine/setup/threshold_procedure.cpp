#include "engine/setup/threshold_procedure.h"

#include <algorithm>

namespace reachstim::setup {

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
  thresholdFound_[index(m)] = false;
  maximumFound_[index(m)] = false;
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

ActuatorCommand ThresholdProcedure::step(const SensorFrame&) {
  ActuatorCommand command = ActuatorCommand::safe();
  if (state_ != State::Ramping) {
    return command;
  }
  charge_ = std::min(charge_ + config_.ramp_uC_per_s * kSamplePeriod, config_.search_limit_uC);
  command.charge_uC[index(muscle_)] = charge_;
  command.brakes_lock[index(jointOf(muscle_))] = false;
  return command;
}

}  // namespace reachstim::setup
