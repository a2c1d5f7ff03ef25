#pragma once
// The safety supervisor: the last step of every tick before anything reaches the devices
// (ARCHITECTURE.md "Safety is part of the tick"). It checks the proposed command and the sensor
// frame, and on any violation returns ActuatorCommand::safe() (all charges 0, all brakes locked)
// in that same tick, reports one Event, and stays latched in the safe state until a therapist
// resets it explicitly.
//
// Checks, in this order (the first that fails names the fault):
//  1. emergency stop raised by any EStopSource; then a device whose link is gone (frame.device_lost,
//     its port vanished) and a stimulator that refused the last command (a negative acknowledgement):
//     both known for certain, so they stop at once (SCIENCEMODE.md 4.1);
//  2. loop overruns: one overrun is an Overrun event only (the stimulator keeps its last pulse for
//     one more 40 ms period); more than max_consecutive_overruns in a row is a fault;
//  3. sensor freshness: the frame's time must advance with valid angles at least every
//     sensor_stale_after_s (measured on the tick clock, so the frame's own time base does not
//     matter; a frame with angles_valid == false does not count as fresh);
//  4. stimulator acknowledgement: more than max_missed_acks consecutive missing acks (the first
//     tick is exempt: nothing was sent before it). RehaStim's own E-stop powers the unit off without
//     telling the PC, so missing acks are how we notice it (SCIENCEMODE.md 3.2 and 4.1);
//  5. joint angles finite and inside [angle_min, angle_max] (skipped while angles_valid is false);
//  6. no joint reading moving faster than max_joint_speed_rad_s between two fresh frames (an encoder that
//     jumps: no arm in the exoskeleton moves that fast);
//  7. every brake this supervisor commanded locked at least brake_response_s ago reads locked (a brake
//     that failed open; skipped while angles_valid is false);
//  8. charge per muscle finite, >= 0, <= its calibrated maximum and <= the device limit;
//  9. no joint held by its brake slides more than max_locked_slip_rad through it: the angle a joint has
//     kSlipAnchorAfter_s after its brake was commanded locked (engaged, the joint stopped) is where it is
//     held; a load the brake cannot hold (an extra weight, a push, a worn brake) ends in the safe state.
// Every comparison is written so that NaN, in the data or in the limits, counts as a violation.

#include "engine/common/arm.h"
#include "engine/common/telemetry.h"
#include "engine/common/tick_io.h"
#include "engine/runtime/tick_handler.h"  // TickContext only (header-only vocabulary)
#include "engine/safety/emergency_stop.h"

#include <array>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

namespace reachstim {

// RehaStim maxima: 127 mA x 500 us = 63.5 uC per pulse phase (paper section 2.3).
inline constexpr double kDeviceMaxChargeUC = 63.5;

struct SafetyLimits {
  MuscleArray max_charge_uC{};  // calibrated maximal tolerated charge per muscle (paper 2.3)
  double device_max_uC = kDeviceMaxChargeUC;
  JointArray angle_min{};  // rad; defaults (empty ranges) fail preflight and every frame
  JointArray angle_max{};
  double sensor_stale_after_s = 0.2;
  int max_missed_acks = 2;             // consecutive; one more is a fault
  int max_consecutive_overruns = 2;    // consecutive; one more is a fault
  double max_joint_speed_rad_s = 6.0;  // ~340 deg/s; a falling forearm stays well below
  double brake_response_s = 0.2;       // a brake commanded locked reads locked within this time
  // The slip a locked joint may make before it is a fault: well above the 1.5 deg the mover reports and
  // corrects as a brake slip (MotionConfig::slip_threshold_rad) and the up to ~6 deg a threshold ramp's
  // decaying contraction pushes its locked joint (docs/SAFETY.md).
  double max_locked_slip_rad = 10.0 * M_PI / 180.0;
};

// How long after a lock command the joint's angle becomes where the brake holds it (check 9): the coil has
// engaged (30 ms) and the joint has stopped against it.
inline constexpr double kSlipAnchorAfter_s = 0.5;

// Any thread; real-time safe. True when supervise() wrote an event (all its events have a detail).
inline bool hasEvent(const Event& event) {
  return event.detail[0] != '\0';
}

class SafetySupervisor {
 public:
  // Any thread, before the tick starts. The EmergencyStop must outlive the supervisor.
  SafetySupervisor(const SafetyLimits& limits, EmergencyStop& emergencyStop);
  SafetySupervisor(const SafetySupervisor&) = delete;
  SafetySupervisor& operator=(const SafetySupervisor&) = delete;

  // Tick thread only; real-time safe. Returns the command to send: `proposed` unchanged when all
  // checks pass, ActuatorCommand::safe() on a fault and while latched. *eventOut (if not null) is
  // always written: an event, or an empty Event (hasEvent() == false) when nothing happened.
  ActuatorCommand supervise(const SensorFrame& frame, const ActuatorCommand& proposed,
                            const TickContext& context, Event* eventOut) noexcept;

  // Tick thread only (the GUI sends the request through the command mailbox); real-time safe.
  // The explicit therapist action that leaves the safe state: clears the latch and the emergency
  // stop. If the cause persists, the next tick latches again with a new event.
  void therapistReset() noexcept;

  // Any thread; real-time safe.
  bool latched() const noexcept { return latched_.load(std::memory_order_acquire); }
  // Tick thread only; real-time safe. The detail of the fault that latched last ("" if none yet);
  // other threads read it from the Event instead.
  const char* lastFaultReason() const noexcept { return reason_.data(); }
  // Any thread; real-time safe.
  const SafetyLimits& limits() const noexcept { return limits_; }

  // Any thread; not real-time safe. Problems with the limits, empty when they are usable
  // (STYLE.md item 11: shown to the therapist before "Start"; no side effects).
  static std::vector<std::string> preflight(const SafetyLimits& limits);
  // Any thread; not real-time safe. preflight() of this supervisor's own limits.
  std::vector<std::string> preflight() const { return preflight(limits_); }

 private:
  // Writes the first violated check into *event; false when everything is fine.
  bool findFault(const SensorFrame& frame, const ActuatorCommand& proposed, const TickContext& context,
                 Event* event) const noexcept;
  void updateCounters(const SensorFrame& frame, const TickContext& context) noexcept;

  const SafetyLimits limits_;
  EmergencyStop& emergencyStop_;
  std::atomic<bool> latched_{false};
  std::array<char, sizeof(Event::detail)> reason_{};
  bool started_ = false;
  double lastFrameTime_ = 0.0;
  double lastFreshAt_s_ = 0.0;  // tick time at which the frame last advanced
  int missedAcks_ = 0;
  int consecutiveOverruns_ = 0;
  JointArray lastFreshAngles_{};   // of the last fresh valid frame (check 6)
  JointArray jointSpeed_rad_s_{};  // between the last two fresh valid frames
  BrakeArray commandedLock_{};     // what the last supervise() returned (check 7)
  JointArray lockedSince_s_{};     // tick time at which commandedLock_ became true
  JointArray heldAt_{};            // check 9: where each locked joint is held
  BrakeArray heldKnown_{};         // heldAt_ is set (the lock is older than kSlipAnchorAfter_s)
};

}  // namespace reachstim
