#include "engine/motion/joint_activation.h"

#include <algorithm>
#include <cmath>

namespace reachstim::motion {

void JointActivation::begin(double target, double measured) {
  target_ = target;
  end_ = JointEnd::None;
  activeSamples_ = 0;
  saturatedSamples_ = 0;
  rampIndex_ = 0;
  rampSamples_ = static_cast<int>(std::lround(law_.rampDuration() / kSamplePeriod));
  signal_ = 0.0;
  startAngle_ = measured;
  onsetSignal_ = std::nan("");
  signalCount_ = 0;
  if (rampSamples_ > 0) {
    phase_ = JointPhase::RampUp;
  } else {
    phase_ = JointPhase::Active;
    law_.activate(measured, target_);
  }
}

void JointActivation::abort() {
  if (busy()) {
    end_ = JointEnd::Aborted;
    // Only a signal the closed loop reached is worth remembering; a partial ramp is not.
    if (phase_ == JointPhase::Active || phase_ == JointPhase::Locking) {
      law_.finish(signal_);
    }
  }
  phase_ = JointPhase::Done;
  signal_ = 0.0;
}

void JointActivation::noteOnset(double measured) {
  signals_[static_cast<std::size_t>(signalCount_ % kMaxOnsetLag)] = signal_;
  ++signalCount_;
  const double toward = target_ >= startAngle_ ? measured - startAngle_ : startAngle_ - measured;
  if (!std::isnan(onsetSignal_) || toward < config_.onset_rad) {
    return;
  }
  // The muscle answers a delay late: the charge that started the motion was applied that much earlier
  // (or, if the joint moved at once, the charge it was released with).
  const int lag = std::clamp(config_.onset_lag_samples, 0, kMaxOnsetLag - 1);
  const int back = std::min(lag, signalCount_ - 1);
  onsetSignal_ = signals_[static_cast<std::size_t>((signalCount_ - 1 - back) % kMaxOnsetLag)];
}

JointTick JointActivation::step(double measured) {
  JointTick tick;
  tick.reference = std::nan("");
  switch (phase_) {
    case JointPhase::Idle:
    case JointPhase::Done:
      tick.phase = phase_;
      return tick;
    case JointPhase::RampUp: {
      ++rampIndex_;
      // The last ramp sample is the stored value itself: x * n / n can round one ulp above x, and a
      // stored charge at the calibrated maximum (the paper's controller stores its last, often saturated,
      // charge) would then trip the supervisor's charge limit.
      signal_ = rampIndex_ >= rampSamples_
                    ? law_.rampTarget()
                    : law_.rampTarget() * static_cast<double>(rampIndex_) / rampSamples_;
      tick.phase = JointPhase::RampUp;
      tick.signal = signal_;
      if (rampIndex_ >= rampSamples_) {
        // The ramp has reached the stored intensity: release the brake from the next tick on.
        phase_ = JointPhase::Active;
        law_.activate(measured, target_);
      }
      return tick;
    }
    case JointPhase::Active: {
      ++activeSamples_;
      history_[activeSamples_ % kHistory] = measured;
      const double velocity =
          activeSamples_ > kHistory
              ? (measured - history_[(activeSamples_ + 1) % kHistory]) / ((kHistory - 1) * kSamplePeriod)
              : 0.0;
      signal_ = law_.step(measured, velocity);
      saturatedSamples_ = law_.saturated() ? saturatedSamples_ + 1 : 0;
      tick.phase = JointPhase::Active;
      tick.signal = signal_;
      tick.reference = law_.reference();
      noteOnset(measured);
      // Beyond the paper: with a lead time the error rule also locks a joint that will reach the band
      // within the muscle's delay, so a joint moving fast does not overshoot while its brake engages.
      const double predicted = measured + velocity * lead_s_;
      const double error = target_ - measured;
      const double predictedError = target_ - predicted;
      const double band = lockBand_ > 0.0 ? lockBand_ : config_.tolerance_rad;
      const bool inBand = std::abs(error) < band;
      const bool arriving = std::abs(predictedError) < band ||
                            (error > 0) != (predictedError > 0);  // crosses the target within the lead
      const bool reached = law_.referenceSettled() && (inBand || arriving);
      if (reached) {
        end_ = JointEnd::Reached;
      } else if (saturatedSamples_ * kSamplePeriod > config_.saturation_limit_s) {
        end_ = JointEnd::Saturated;
      } else if (activeSamples_ * kSamplePeriod > config_.activation_timeout_s) {
        end_ = JointEnd::TimedOut;
      }
      tick.brake_locked = end_ != JointEnd::None;
      if (end_ != JointEnd::None) {
        // Lock now; the last charge keeps holding the arm while the brake engages.
        phase_ = JointPhase::Locking;
        law_.finish(signal_);
      }
      return tick;
    }
    case JointPhase::Locking:
      tick.phase = JointPhase::Locking;
      tick.signal = signal_;
      phase_ = JointPhase::Done;
      signal_ = 0.0;
      return tick;
  }
  return tick;
}

}  // namespace reachstim::motion
