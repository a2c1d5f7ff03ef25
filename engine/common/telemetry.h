#pragma once
// Records that leave the real-time tick through fixed-size queues (ARCHITECTURE.md "Publish"):
// one TelemetryRecord per tick, and Events when something happens. Trivially copyable, fixed size.

#include "engine/common/arm.h"
#include "engine/common/c_format.h"

#include <array>
#include <cstdint>
#include <limits>

namespace reachstim {

inline constexpr double kNoReference = std::numeric_limits<double>::quiet_NaN();

struct TelemetryRecord {
  double time_s = 0.0;
  JointArray angles{};                                             // measured, rad
  JointArray reference{kNoReference, kNoReference, kNoReference};  // NaN while a joint is not controlled
  MuscleArray charge_uC{};                                         // applied pulse charge
  BrakeArray brakes_locked{true, true, true};
  std::array<double, 3> tracker_k{};  // hand in the tracker frame, m
  bool tracker_valid = false;
  std::int32_t movement = -1;      // index of the movement command in the task, -1 = none
  std::int32_t active_joint = -1;  // index(Joint) of the joint being controlled, -1 = none
  std::int32_t phase = 0;          // motion::JointPhase of the active joint (0 = idle)
};

enum class EventKind : std::uint8_t {
  Info,
  PhaseChange,     // a joint controller started / stopped, a movement began / ended
  Confirmation,    // the user answered GO/STOP, confirm/cancel
  BrakeSlip,       // a locked joint drifted
  SafetyFault,     // the supervisor stopped stimulation
  EmergencyStop,   // an explicit emergency-stop request
  Overrun,         // the real-time loop missed a deadline
  FatigueWarning,  // a muscle's headroom ran low or the shoulder model drifted (motion/fatigue_watch.h)
};

const char* name(EventKind kind);

struct Event {
  double time_s = 0.0;
  EventKind kind = EventKind::Info;
  std::array<char, 96> detail{};  // NUL-terminated, truncated; fixed size so it can cross RT queues

  // Real-time safe (no allocation): formats into the fixed buffer, numbers with '.' (c_format.h).
  template <typename... Args>
  static Event make(double time_s, EventKind kind, const char* format, Args... args) {
    Event e;
    e.time_s = time_s;
    e.kind = kind;
    if constexpr (sizeof...(Args) == 0) {
      formatC(e.detail.data(), e.detail.size(), "%s", format);
    } else {
      formatC(e.detail.data(), e.detail.size(), format, args...);
    }
    return e;
  }
};

inline const char* name(EventKind kind) {
  switch (kind) {
    case EventKind::Info:
      return "info";
    case EventKind::PhaseChange:
      return "phase";
    case EventKind::Confirmation:
      return "confirmation";
    case EventKind::BrakeSlip:
      return "brake_slip";
    case EventKind::SafetyFault:
      return "safety_fault";
    case EventKind::EmergencyStop:
      return "emergency_stop";
    case EventKind::Overrun:
      return "overrun";
    case EventKind::FatigueWarning:
      return "fatigue_warning";
  }
  return "unknown";
}

}  // namespace reachstim
