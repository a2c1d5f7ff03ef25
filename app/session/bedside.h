#pragma once
// The virtual bedside: one virtual-clock loop over the virtual patient in which an engine procedure
// proposes each tick's command, the safety supervisor bounds it, and the patient advances 40 ms.
// Used by the simulated set-up session; calling thread only; not real-time (allocates nothing per tick,
// but runs as fast as the simulation allows).

#include "devices/sim/virtual_patient.h"
#include "engine/safety/supervisor.h"

#include <memory>

namespace reachstim::session {

class Bedside {
 public:
  Bedside(sim::VirtualPatient& patient, const SafetyLimits& limits);

  // The next sensor frame (encoders, tracker, the last acknowledgement).
  SensorFrame read();
  // Supervises and applies one tick's command, then advances the patient by one sample period.
  // False once the supervisor has latched (the set-up must stop).
  bool apply(const SensorFrame& frame, const ActuatorCommand& proposed);
  // New limits (e.g. once the thresholds are known); the latch is kept.
  void setLimits(const SafetyLimits& limits);

  // The simulated therapist guides the arm to `pose` with the brakes released, then the brakes lock and
  // the guidance is released. False when the arm did not get there within `timeout_s`.
  bool placeArm(const JointArray& pose, double speed_rad_s, double timeout_s = 20.0);
  // Lets `seconds` pass with the given command (e.g. everything locked, nothing stimulated).
  void wait(double seconds, const ActuatorCommand& command = ActuatorCommand::safe());

  double time() const { return tickIndex_ * kSamplePeriod; }
  const char* faultReason() const { return supervisor_->lastFaultReason(); }
  sim::VirtualPatient& patient() { return patient_; }

 private:
  sim::VirtualPatient& patient_;
  EmergencyStop emergencyStop_;
  std::unique_ptr<SafetySupervisor> supervisor_;
  bool lastAck_ = true;
  std::uint64_t tickIndex_ = 0;
};

}  // namespace reachstim::session
