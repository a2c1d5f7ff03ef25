#include "engine/setup/step_response_procedure.h"

#include <cmath>

namespace reachstim::setup {

namespace {
int samplesFor(double seconds) {
  return static_cast<int>(std::lround(seconds / kSamplePeriod));
}
}  // namespace

StepResponseProcedure::StepResponseProcedure(const StepResponseConfig& config) : config_(config) {
  const auto capacity = static_cast<size_t>(samplesFor(config_.recorded_hold_s + config_.step_s) + 1);
  charges_.reserve(capacity);
  angles_.reserve(capacity);
}

void StepResponseProcedure::start(const MuscleCalibration& dm) {
  const double range = dm.max_uC - dm.threshold_uC;
  low_ = dm.threshold_uC + config_.low_fraction * range;
  high_ = dm.threshold_uC + config_.high_fraction * range;
  charges_.clear();
  angles_.clear();
  tick_ = 0;
  state_ = State::RampingIn;
}

void StepResponseProcedure::stop() {
  state_ = State::Stopped;
}

double StepResponseProcedure::progress() const {
  const int total = samplesFor(config_.ramp_in_s + config_.hold_s + config_.step_s);
  if (state_ == State::Recorded) {
    return 1.0;
  }
  return std::min(1.0, static_cast<double>(tick_) / total);
}

ActuatorCommand StepResponseProcedure::step(const SensorFrame& frame) {
  ActuatorCommand command = ActuatorCommand::safe();
  if (state_ == State::Idle || state_ == State::Recorded || state_ == State::Stopped) {
    return command;
  }
  const int rampEnd = samplesFor(config_.ramp_in_s);
  const int holdEnd = rampEnd + samplesFor(config_.hold_s);
  const int recordFrom = holdEnd - samplesFor(config_.recorded_hold_s);
  const int stepEnd = holdEnd + samplesFor(config_.step_s);
  ++tick_;
  double charge = low_;
  if (tick_ <= rampEnd) {
    state_ = State::RampingIn;
    charge = low_ * tick_ / std::max(rampEnd, 1);
  } else {
    command.brakes_lock[index(Joint::ShoulderElevation)] = false;
    state_ = tick_ <= holdEnd ? State::Holding : State::Stepping;
    charge = tick_ <= holdEnd ? low_ : high_;
  }
  const double angle = frame.angles[index(Joint::ShoulderElevation)];
  if (tick_ > recordFrom && tick_ <= stepEnd && frame.angles_valid && std::isfinite(angle) &&
      charges_.size() < charges_.capacity()) {
    charges_.push_back(charge);
    angles_.push_back(angle);
  }
  if (tick_ >= stepEnd || (state_ == State::Stepping && angle > config_.angle_guard_rad)) {
    state_ = State::Recorded;
    return ActuatorCommand::safe();
  }
  command.charge_uC[index(Muscle::DeltoidMedial)] = charge;
  return command;
}

Result<ShoulderIdentification> StepResponseProcedure::identify() const {
  if (state_ != State::Recorded) {
    return Error{"the step response has not been recorded yet"};
  }
  Result<identification::ArxFit> best = Error{"no delay tried"};
  for (int d = config_.delay_min; d <= config_.delay_max; ++d) {
    auto fit = identification::identifyArxIv(charges_, angles_, d);
    if (fit && (!best || fit->fit_percent > best->fit_percent)) {
      best = fit;
    } else if (!fit && !best) {
      best = fit;  // keep the most recent reason in case none succeeds
    }
  }
  if (!best) {
    return Error{"identification failed: " + best.error()};
  }
  auto design = control::designPolePlacement(best->model, config_.design);
  if (!design) {
    return Error{"controller design failed: " + design.error()};
  }
  return ShoulderIdentification{*best, *design};
}

}  // namespace reachstim::setup
