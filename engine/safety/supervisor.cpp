#include "engine/safety/supervisor.h"

#include "engine/common/c_format.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace reachstim {

namespace {

// Every test below is "inside", so that a NaN on either side lands on the fault branch.
bool atMost(double value, double limit) {
  return value <= limit;
}

}  // namespace

SafetySupervisor::SafetySupervisor(const SafetyLimits& limits, EmergencyStop& emergencyStop)
    : limits_(limits), emergencyStop_(emergencyStop) {}

void SafetySupervisor::updateCounters(const SensorFrame& frame, const TickContext& context) noexcept {
  if (!started_) {
    started_ = true;
    lastFrameTime_ = -std::numeric_limits<double>::infinity();
    lastFreshAt_s_ = context.now_s;  // supervision starts fresh
  } else {
    missedAcks_ = frame.stimulator_ack ? 0 : missedAcks_ + 1;
  }
  if (frame.angles_valid && frame.time_s > lastFrameTime_) {  // false for a NaN time
    const double dt = frame.time_s - lastFrameTime_;          // +inf for the first frame: speed 0
    for (Joint j : kAllJoints) {
      const double a = frame.angles[index(j)];
      jointSpeed_rad_s_[index(j)] = std::isfinite(dt) ? std::abs(a - lastFreshAngles_[index(j)]) / dt : 0.0;
      lastFreshAngles_[index(j)] = a;
    }
    lastFrameTime_ = frame.time_s;
    lastFreshAt_s_ = context.now_s;
  }
  consecutiveOverruns_ = context.overrun ? consecutiveOverruns_ + 1 : 0;
  for (Joint j : kAllJoints) {
    const std::size_t i = index(j);
    if (!commandedLock_[i]) {
      heldKnown_[i] = false;
    } else if (!heldKnown_[i] && frame.angles_valid && std::isfinite(frame.angles[i]) &&
               frame.time_s - lockedSince_s_[i] >= kSlipAnchorAfter_s - 1e-9) {
      heldAt_[i] = frame.angles[i];
      heldKnown_[i] = true;
    }
  }
}

bool SafetySupervisor::findFault(const SensorFrame& frame, const ActuatorCommand& proposed,
                                 const TickContext& context, Event* event) const noexcept {
  const double t = context.now_s;
  if (emergencyStop_.raised()) {
    *event = Event::make(t, EventKind::EmergencyStop, "emergency stop from %s",
                         name(emergencyStop_.firstSource()));
    return true;
  }
  if (frame.device_lost != nullptr) {
    *event = Event::make(t, EventKind::SafetyFault, "%s link lost (its port vanished)", frame.device_lost);
    return true;
  }
  if (frame.stimulator_refused) {
    *event = Event::make(t, EventKind::SafetyFault,
                         "stimulator refused the last command (negative acknowledgement)");
    return true;
  }
  if (consecutiveOverruns_ > limits_.max_consecutive_overruns) {
    *event = Event::make(t, EventKind::SafetyFault, "%d consecutive loop overruns (limit %d)",
                         consecutiveOverruns_, limits_.max_consecutive_overruns);
    return true;
  }
  const double age = t - lastFreshAt_s_;
  if (!atMost(age, limits_.sensor_stale_after_s)) {
    *event = Event::make(t, EventKind::SafetyFault, "sensor data stale for %.3f s (limit %.3f s)", age,
                         limits_.sensor_stale_after_s);
    return true;
  }
  if (missedAcks_ > limits_.max_missed_acks) {
    *event = Event::make(t, EventKind::SafetyFault, "stimulator missed %d acks in a row (limit %d)",
                         missedAcks_, limits_.max_missed_acks);
    return true;
  }
  if (frame.angles_valid) {
    for (Joint j : kAllJoints) {
      const double a = frame.angles[index(j)];
      if (!(atMost(limits_.angle_min[index(j)], a) && atMost(a, limits_.angle_max[index(j)]))) {
        *event = Event::make(t, EventKind::SafetyFault, "%s angle %.4f rad outside [%.4f, %.4f]",
                             name(j).data(), a, limits_.angle_min[index(j)], limits_.angle_max[index(j)]);
        return true;
      }
    }
  }
  for (Joint j : kAllJoints) {
    const double speed = jointSpeed_rad_s_[index(j)];
    if (std::isfinite(speed) && !atMost(speed, limits_.max_joint_speed_rad_s)) {  // NaN angles: check 5
      *event = Event::make(t, EventKind::SafetyFault, "%s encoder jumped (%.1f rad/s, limit %.1f rad/s)",
                           name(j).data(), speed, limits_.max_joint_speed_rad_s);
      return true;
    }
    // On the device's own clock: a tick that ran late (the runner stalled) gives the brake no time.
    const double lockedFor = frame.time_s - lockedSince_s_[index(j)];
    if (frame.angles_valid && commandedLock_[index(j)] && !frame.brakes_locked[index(j)] &&
        lockedFor >= limits_.brake_response_s - 1e-9) {
      *event = Event::make(t, EventKind::SafetyFault, "%s brake does not hold (told to lock %.3f s ago)",
                           name(j).data(), lockedFor);
      return true;
    }
  }
  for (Joint j : kAllJoints) {
    const double slid = std::abs(frame.angles[index(j)] - heldAt_[index(j)]);
    if (frame.angles_valid && heldKnown_[index(j)] && !atMost(slid, limits_.max_locked_slip_rad)) {
      *event = Event::make(t, EventKind::SafetyFault,
                           "brake slip on %s: %.1f deg through the locked brake (allowed %.1f deg)",
                           name(j).data(), slid * 180.0 / M_PI, limits_.max_locked_slip_rad * 180.0 / M_PI);
      return true;
    }
  }
  for (Muscle m : kAllMuscles) {
    const double q = proposed.charge_uC[index(m)];
    if (!atMost(0.0, q)) {
      *event = Event::make(t, EventKind::SafetyFault, "%s charge %.3f uC is not a valid charge",
                           name(m).data(), q);
      return true;
    }
    if (!atMost(q, limits_.device_max_uC)) {
      *event = Event::make(t, EventKind::SafetyFault, "%s charge %.3f uC above device limit %.3f uC",
                           name(m).data(), q, limits_.device_max_uC);
      return true;
    }
    if (!atMost(q, limits_.max_charge_uC[index(m)])) {
      *event = Event::make(t, EventKind::SafetyFault, "%s charge %.3f uC above calibrated max %.3f uC",
                           name(m).data(), q, limits_.max_charge_uC[index(m)]);
      return true;
    }
  }
  return false;
}

ActuatorCommand SafetySupervisor::supervise(const SensorFrame& frame, const ActuatorCommand& proposed,
                                            const TickContext& context, Event* eventOut) noexcept {
  Event event;                     // empty: no event
  updateCounters(frame, context);  // counters keep running while latched, so a reset sees the truth
  ActuatorCommand out = proposed;
  if (latched()) {
    out = ActuatorCommand::safe();
  } else if (findFault(frame, proposed, context, &event)) {
    std::memcpy(reason_.data(), event.detail.data(), reason_.size());
    latched_.store(true, std::memory_order_release);
    out = ActuatorCommand::safe();
  } else if (context.overrun) {
    event = Event::make(context.now_s, EventKind::Overrun, "loop overrun (%d in a row, limit %d)",
                        consecutiveOverruns_, limits_.max_consecutive_overruns);
  }
  for (Joint j : kAllJoints) {
    if (out.brakes_lock[index(j)] && !commandedLock_[index(j)]) {
      lockedSince_s_[index(j)] = frame.time_s;
    }
    commandedLock_[index(j)] = out.brakes_lock[index(j)];
  }
  if (eventOut != nullptr) {
    *eventOut = event;
  }
  return out;
}

void SafetySupervisor::therapistReset() noexcept {
  emergencyStop_.clear();
  latched_.store(false, std::memory_order_release);
}

std::vector<std::string> SafetySupervisor::preflight(const SafetyLimits& limits) {
  std::vector<std::string> problems;
  const auto fmt = [](double v) { return formatC("%f", v); };
  if (!(limits.device_max_uC > 0.0 && limits.device_max_uC <= kDeviceMaxChargeUC)) {
    problems.push_back("device charge limit " + fmt(limits.device_max_uC) + " uC is not in (0, " +
                       fmt(kDeviceMaxChargeUC) + "] uC (127 mA x 500 us)");
  }
  for (Muscle m : kAllMuscles) {
    const double q = limits.max_charge_uC[index(m)];
    const std::string muscle(name(m));
    if (!(q > 0.0)) {
      problems.push_back(muscle + ": calibrated max charge " + fmt(q) +
                         " uC is not positive (not calibrated?)");
    } else if (!(q <= limits.device_max_uC)) {
      problems.push_back(muscle + ": calibrated max charge " + fmt(q) + " uC is above the device limit " +
                         fmt(limits.device_max_uC) + " uC");
    }
  }
  for (Joint j : kAllJoints) {
    const double lo = limits.angle_min[index(j)], hi = limits.angle_max[index(j)];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
      problems.push_back(std::string(name(j)) + ": angle range [" + fmt(lo) + ", " + fmt(hi) +
                         "] rad is empty or not finite");
    }
  }
  if (!(limits.sensor_stale_after_s > 0.0 && std::isfinite(limits.sensor_stale_after_s))) {
    problems.push_back("sensor staleness limit " + fmt(limits.sensor_stale_after_s) + " s is not positive");
  }
  if (!(limits.max_joint_speed_rad_s > 0.0)) {
    problems.push_back("joint speed limit " + fmt(limits.max_joint_speed_rad_s) + " rad/s is not positive");
  }
  if (!(limits.brake_response_s >= 0.0 && std::isfinite(limits.brake_response_s))) {
    problems.push_back("brake response allowance " + fmt(limits.brake_response_s) + " s is not >= 0");
  }
  if (!(limits.max_locked_slip_rad > 0.0)) {
    problems.push_back("allowed brake slip " + fmt(limits.max_locked_slip_rad) + " rad is not positive");
  }
  if (limits.max_missed_acks < 0) {
    problems.push_back("max missed acks " + std::to_string(limits.max_missed_acks) + " is negative");
  }
  if (limits.max_consecutive_overruns < 0) {
    problems.push_back("max consecutive overruns " + std::to_string(limits.max_consecutive_overruns) +
                       " is negative");
  }
  return problems;
}

}  // namespace reachstim
