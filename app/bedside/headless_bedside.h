#pragma once
// The headless bedside: a virtual-clock loop in which an engine procedure proposes each tick's command
// through the one SupervisedStep, and the simulated world then advances by one sample period. The headless
// set-up (simulated_setup.cpp) plays the therapist on it, so it needs a backend with a clock and hands (the
// virtual patient). Calling thread only; not real-time (allocates nothing per tick, but runs as fast as the
// simulation allows).

#include "app/bedside/backends.h"
#include "app/bedside/supervised_step.h"

#include <memory>

namespace reachstim::bedside {

class HeadlessBedside {
 public:
  // `backends` must be complete and have a clock and hands (HeadlessBedside::usable()).
  HeadlessBedside(const Backends& backends, const SafetyLimits& limits);
  static bool usable(const Backends& backends) {
    return backends.complete() && backends.clock && backends.hands;
  }

  // One tick: read the devices, propose = decide(frame), supervise and write it, advance the world by one
  // period. False once the supervisor has latched (the set-up must stop).
  template <class Decide>
  bool tick(Decide&& decide);
  // What the last tick read and wrote (before the first tick: an empty frame, the safe command).
  const SupervisedOutput& lastOutput() const { return lastOutput_; }
  // New limits (e.g. once the thresholds are known); the latch is kept.
  void setLimits(const SafetyLimits& limits) { step_.setLimits(limits); }

  // The simulated therapist guides the arm to `pose` with the brakes released, then the brakes lock and
  // the guidance is released (with `letGo` false the hands stay on the arm). False when the arm did not get
  // there within `timeout_s`.
  bool placeArm(const JointArray& pose, double speed_rad_s, double timeout_s = 20.0, bool letGo = true);
  // Lets `seconds` pass with the given command (e.g. everything locked, nothing stimulated).
  void wait(double seconds, const ActuatorCommand& command = ActuatorCommand::safe());

  double time() const { return static_cast<double>(tickIndex_) * kSamplePeriod; }
  const char* faultReason() const { return step_.faultReason(); }
  // The supervisor has latched: the set-up must stop.
  bool latched() const { return step_.latched(); }
  // Only with usable() backends.
  ArmGuide& hands() { return *backends_.hands; }

 private:
  template <class Decide>
  class Client final : public StepClient {
   public:
    Client(Decide& decide, SupervisedOutput& output) : decide_(decide), output_(output) {}
    ActuatorCommand decide(const SensorFrame& frame, const TickContext&) noexcept override {
      return decide_(frame);
    }
    void publish(const SupervisedOutput& output, TelemetryRecord&, const TickContext&) noexcept override {
      output_ = output;
    }

   private:
    Decide& decide_;
    SupervisedOutput& output_;
  };

  TickContext nextContext() const;

  Backends backends_;
  EmergencyStop emergencyStop_;
  SupervisedStep step_;
  SupervisedOutput lastOutput_;
  std::uint64_t tickIndex_ = 0;
};

template <class Decide>
bool HeadlessBedside::tick(Decide&& decide) {
  Client<std::remove_reference_t<Decide>> client(decide, lastOutput_);
  step_.run(nextContext(), client);
  if (backends_.clock) {
    backends_.clock->advance(kSamplePeriod);
  }
  ++tickIndex_;
  return !step_.latched();
}

}  // namespace reachstim::bedside
