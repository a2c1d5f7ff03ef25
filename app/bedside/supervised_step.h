#pragma once
// The one supervised step of every tick that can stimulate (ARCHITECTURE.md "One tick"): read the
// devices (stamped with the device's own sample time, so a frozen encoder shows as stale), let the caller
// decide, pass its proposal through the safety supervisor, write charges and brakes (and stop every
// channel once latched: a stimulator that stopped acknowledging may not have applied the zeros), then hand
// the supervised result and its telemetry record to the caller to publish. The trial tick (ArmSystem),
// the headless set-up (HeadlessBedside) and the GUI's set-up activities (SupervisedActivity) all run
// through run(); nothing else writes to a stimulator.
//
// The emergency stop: the constructor registers the devices' any-thread stops (Stimulator::stopAll(),
// Exoskeleton::lockAllBrakes()) as reactions of the EmergencyStop, so whoever raises it stops the
// devices from its own thread at once; the step then latches in the tick that sees the flag, as every
// other fault does. A stop raised while a step is writing is repeated after its writes.
//
// Threads: construction and setLimits() outside the tick; run() and the rest on the tick thread only,
// real-time safe.

#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/hand_tracker.h"
#include "devices/interfaces/stimulator.h"
#include "engine/common/telemetry.h"
#include "engine/runtime/tick_handler.h"
#include "engine/safety/supervisor.h"

#include <cstdint>
#include <memory>

namespace reachstim::bedside {

// What one step did: the frame it read, the command it wrote, the supervisor's event (hasEvent() may be
// false) and whether the supervisor is latched now / latched in this step.
struct SupervisedOutput {
  SensorFrame frame;
  ActuatorCommand command;
  Event event;
  bool latched = false;
  bool newly_latched = false;
};

// The caller's part of a step. Tick thread only; real-time safe.
class StepClient {
 public:
  virtual ~StepClient() = default;
  // What the caller wants written this tick, decided from the frame just read.
  virtual ActuatorCommand decide(const SensorFrame& frame, const TickContext& context) noexcept = 0;
  // After the write: publish `record` (time, angles, charges, brakes, tracker filled in; the caller adds
  // what only it knows) and react to the result (a latch, its event).
  virtual void publish(const SupervisedOutput& output, TelemetryRecord& record,
                       const TickContext& context) noexcept = 0;
};

class SupervisedStep {
 public:
  // Outside the tick. The stop flag must outlive the step, and the devices every raise of the flag (its
  // reactions call them).
  SupervisedStep(Stimulator& stimulator, Exoskeleton& exoskeleton, HandTracker& tracker,
                 EmergencyStop& emergencyStop, const SafetyLimits& limits);

  // Tick thread; real-time safe. One whole step: read -> decide -> supervise -> write -> publish.
  void run(const TickContext& context, StepClient& client) noexcept;

  // Tick thread (the command arrives through the caller's mailbox); real-time safe.
  void therapistReset() noexcept { supervisor_->therapistReset(); }
  // Outside the tick; allocates. New limits (e.g. once the thresholds are known); a latch is kept.
  void setLimits(const SafetyLimits& limits);

  // Any thread; real-time safe.
  bool latched() const noexcept { return supervisor_->latched(); }
  // Tick thread; real-time safe. Why the supervisor latched last ("" if never).
  const char* faultReason() const noexcept { return supervisor_->lastFaultReason(); }

 private:
  SensorFrame read(double now_s) noexcept;

  Stimulator& stimulator_;
  Exoskeleton& exoskeleton_;
  HandTracker& tracker_;
  EmergencyStop& emergencyStop_;
  std::unique_ptr<SafetySupervisor> supervisor_;
  bool lastAck_ = true;
  bool lastRefused_ = false;      // the last send() was answered with a negative acknowledgement
  std::uint64_t nackedSeen_ = 0;  // the stimulator's negative acknowledgements counted so far
};

}  // namespace reachstim::bedside
