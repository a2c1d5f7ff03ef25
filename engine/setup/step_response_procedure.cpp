#include "engine/setup/step_response_procedure.h"

#include <algorithm>
#include <cmath>

namespace reachstim::setup {

namespace {
int samplesFor(double seconds) {
  return static_cast<int>(std::lround(seconds / kSamplePeriod));
}
}  // namespace

StepResponseProcedure::StepResponseProcedure(const StepResponseConfig& config)
    : config_(config), lockedJoints_(config.locked_joints) {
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
  lockedJoints_ = HoldingCheck(config_.locked_joints);
  state_ = State::RampingIn;
}

void StepResponseProcedure::stop() {
  state_ = State::Stopped;
}

bool StepResponseProcedure::running(State state) {
  return state == State::RampingIn || state == State::Holding || state == State::Stepping ||
         state == State::Lowering;
}

double StepResponseProcedure::progress() const {
  const int total = samplesFor(config_.ramp_in_s + config_.hold_s + config_.step_s + config_.lower_s);
  if (state_ == State::Recorded) {
    return 1.0;
  }
  return std::min(1.0, static_cast<double>(tick_) / total);
}

void StepResponseProcedure::beginLowering(double charge) {
  state_ = State::Lowering;
  phaseStart_ = tick_;
  lowerFrom_ = charge;
}

bool StepResponseProcedure::armStill() const {
  const auto window = static_cast<std::size_t>(samplesFor(config_.still_window_s));
  if (angles_.size() < window || window == 0) {
    return false;
  }
  const auto [lo, hi] = std::minmax_element(angles_.end() - static_cast<long>(window), angles_.end());
  return *hi - *lo < config_.still_band_rad;
}

ActuatorCommand StepResponseProcedure::step(const SensorFrame& frame) {
  ActuatorCommand command = ActuatorCommand::safe();
  if (state_ == State::Idle || state_ == State::Recorded || state_ == State::Stopped) {
    return command;
  }
  ++tick_;
  const double angle = frame.angles[index(Joint::ShoulderElevation)];
  const bool usable = frame.angles_valid && std::isfinite(angle);
  double charge = low_;
  switch (state_) {
    case State::RampingIn: {
      const int rampTicks = std::max(samplesFor(config_.ramp_in_s), 1);
      charge = low_ * std::min(tick_, rampTicks) / rampTicks;
      if (tick_ >= rampTicks) {
        state_ = State::Holding;
        phaseStart_ = tick_;
        lockedJoints_.start({false, true, true});  // the elevation brake is released from here on
      }
      break;
    }
    case State::Holding: {
      // Keep only the last recorded_hold_s of the hold: the identification starts from the settled arm.
      const auto keep = static_cast<std::size_t>(samplesFor(config_.recorded_hold_s));
      if (usable) {
        if (charges_.size() >= keep && !charges_.empty()) {
          charges_.erase(charges_.begin());
          angles_.erase(angles_.begin());
        }
        charges_.push_back(low_);
        angles_.push_back(angle);
      }
      const double held = (tick_ - phaseStart_) * kSamplePeriod;
      if ((held >= config_.hold_s && armStill()) || held >= config_.max_hold_s) {
        state_ = State::Stepping;
        phaseStart_ = tick_;
      }
      if (lockedJoints_.step(frame) == HoldingCheck::State::Slid) {
        beginLowering(low_);
      }
      break;
    }
    case State::Stepping: {
      charge = high_;
      if (usable && charges_.size() < charges_.capacity()) {
        charges_.push_back(high_);
        angles_.push_back(angle);
      }
      if ((tick_ - phaseStart_) * kSamplePeriod >= config_.step_s ||
          (usable && angle > config_.angle_guard_rad) ||
          lockedJoints_.step(frame) == HoldingCheck::State::Slid) {
        beginLowering(high_);
      }
      break;
    }
    case State::Lowering: {
      const int lowerTicks = std::max(samplesFor(config_.lower_s), 1);
      const int left = lowerTicks - (tick_ - phaseStart_);
      if (left <= 0) {
        state_ = State::Recorded;  // back at the hold's level: the brakes hold the lowered arm
        return ActuatorCommand::safe();
      }
      charge = low_ + (lowerFrom_ - low_) * left / lowerTicks;
      break;
    }
    default:
      break;
  }
  if (state_ != State::RampingIn) {
    command.brakes_lock[index(Joint::ShoulderElevation)] = false;
  }
  command.charge_uC[index(Muscle::DeltoidMedial)] = charge;
  return command;
}

Result<ShoulderIdentification> StepResponseProcedure::identify() const {
  if (lockedJointSlid()) {
    return Error{
        cannotHoldMessage("while the shoulder steps", lockedJoints_.slidJoint(), lockedJoints_.slid_rad()) +
        "; the step was ended and the arm lowered. Check the brakes and the exoskeleton's weight "
        "support before recording the step again"};
  }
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
