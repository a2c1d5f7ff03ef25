#pragma once
// Faults a test can switch on in the virtual patient (STYLE.md 4: every device has a simulated twin
// with failure injection). All off by default; VirtualPatient::setFaults() applies them at once.

#include "engine/common/arm.h"

namespace reachstim::sim {

struct FaultInjection {
  bool freeze_encoders = false;               // read() keeps returning the last reading (stale sensor)
  std::array<bool, kJointCount> nan_angle{};  // read() reports NaN for these joints (valid stays true)
  bool encoders_invalid = false;              // read() reports valid = false (bus error)
  bool stimulator_no_ack = false;             // send() returns false and the output keeps its last charges
  bool stimulator_unplugged = false;          // send() returns false and nothing reaches the muscles
  JointArray encoder_offset_rad{};            // added to read()'s angles (a sudden jump of the reading)
  BrakeArray brake_fails_open{};              // these brakes hold nothing and read unlocked (open coil)
  bool tracker_lost = false;                  // every new camera frame is invalid (marker not seen)
  JointArray extra_load_Nm{};                 // external torque per joint (a cup, a push, a heavy sleeve)
};

}  // namespace reachstim::sim
