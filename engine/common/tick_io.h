#pragma once
// What goes into and comes out of one 25 Hz tick (ARCHITECTURE.md "One tick"). Plain values, fixed
// size, no allocation: these cross the real-time boundary.

#include "engine/common/arm.h"

#include <Eigen/Core>

namespace reachstim {

// One hand/object position from the tracker, in the tracker's own camera frame (metres).
struct TrackerSample {
  double time_s = 0.0;  // when the camera saw it
  Eigen::Vector3d hand_k{0, 0, 0};
  bool valid = false;  // false during dropouts
};

// Everything the tick reads from the devices.
struct SensorFrame {
  double time_s = 0.0;  // monotonic time of the read
  JointArray angles{};  // rad, encoder readings
  bool angles_valid = false;
  BrakeArray brakes_locked{};       // state reported by the exoskeleton
  bool stimulator_ack = false;      // the last stimulation command was acknowledged
  bool stimulator_refused = false;  // ... and the device refused it (a negative acknowledgement)
  // The device whose link is gone (its port vanished), as static text ("stimulator", "exoskeleton");
  // null while both are there.
  const char* device_lost = nullptr;
  TrackerSample tracker;
};

// Everything the tick writes to the devices.
struct ActuatorCommand {
  MuscleArray charge_uC{};  // pulse charge per channel, uC
  BrakeArray brakes_lock{true, true, true};

  static ActuatorCommand safe() { return ActuatorCommand{}; }  // zero charge, all brakes locked
};

}  // namespace reachstim
