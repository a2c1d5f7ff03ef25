#pragma once
// One activation of one joint controller (paper Figure 6): ramp-up with the brake locked, brake release
// and closed-loop control, deactivation by the first of three rules (|error| < 1 deg, control signal
// saturated for > 2 s, active for > 15 s), then the brake locks while the last charge still holds the arm
// for one tick. Tick thread only; real-time safe.

#include "engine/motion/joint_law.h"
#include "engine/motion/motion_config.h"

#include <array>
#include <cmath>

namespace reachstim::motion {

enum class JointPhase { Idle, RampUp, Active, Locking, Done };
enum class JointEnd { None, Reached, Saturated, TimedOut, Aborted };

struct JointTick {
  JointPhase phase = JointPhase::Idle;
  bool brake_locked = true;
  double signal = 0.0;     // control signal of this tick (charge or virtual actuation, uC)
  double reference = 0.0;  // NaN unless Active
};

class JointActivation {
 public:
  JointActivation(JointLaw& law, const MotionConfig& config) : law_(law), config_(config) {}

  // Lead time of the error rule (0 = the paper's rule on the measured angle) and the band the predicted
  // angle must be in (the paper's tolerance when not set).
  void setLeadTime(double seconds) { lead_s_ = seconds; }
  void setLockBand(double rad) { lockBand_ = rad; }

  // Starts a new activation toward `target` from the measured angle.
  void begin(double target, double measured);
  // Advances one 40 ms sample with the measured angle.
  JointTick step(double measured);
  // Stops at once: brake locked, zero signal from the next tick on.
  void abort();

  JointPhase phase() const { return phase_; }
  JointEnd end() const { return end_; }
  bool busy() const {
    return phase_ == JointPhase::RampUp || phase_ == JointPhase::Active || phase_ == JointPhase::Locking;
  }
  double target() const { return target_; }
  double activeSeconds() const { return activeSamples_ * kSamplePeriod; }
  const JointLaw& law() const { return law_; }
  // Beyond the paper (movement_learning.h): the signal one muscle delay (MotionConfig::onset_lag_samples)
  // before the joint had first moved MotionConfig::onset_rad from its start toward the target in this
  // activation; NaN while it has not.
  double onsetSignal() const { return onsetSignal_; }

 private:
  void noteOnset(double measured);

  JointLaw& law_;
  const MotionConfig& config_;
  JointPhase phase_ = JointPhase::Idle;
  JointEnd end_ = JointEnd::None;
  double target_ = 0.0;
  double signal_ = 0.0;
  int rampSamples_ = 0;
  int rampIndex_ = 0;
  int activeSamples_ = 0;
  int saturatedSamples_ = 0;
  static constexpr int kHistory = 4;  // velocity over the last 3 samples (120 ms): noise below 2.5 deg/s
  std::array<double, kHistory> history_{};
  double lead_s_ = 0.0;
  double lockBand_ = 0.0;  // 0 = config tolerance
  double startAngle_ = 0.0;
  double onsetSignal_ = 0.0;
  static constexpr int kMaxOnsetLag = 16;
  std::array<double, kMaxOnsetLag> signals_{};  // the last signals, from the ramp's end on
  int signalCount_ = 0;
};

}  // namespace reachstim::motion
