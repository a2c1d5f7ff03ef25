#pragma once
// The "read" step of a tick (ARCHITECTURE.md "One tick"): encoders, brake states and the newest tracker
// sample into one SensorFrame. Tick thread only; real-time safe if the devices are.

#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/hand_tracker.h"

namespace reachstim::session {

inline SensorFrame readSensors(Exoskeleton& exoskeleton, HandTracker& tracker, bool lastAck, double now_s) {
  SensorFrame frame;
  const ExoskeletonReading exo = exoskeleton.read();
  // The device's own sample time, so a frozen device shows as stale to the supervisor.
  frame.time_s = exo.sample_time_s >= 0.0 ? exo.sample_time_s : now_s;
  frame.angles = exo.angles;
  frame.angles_valid = exo.valid;
  frame.brakes_locked = exo.brakes_locked;
  frame.stimulator_ack = lastAck;
  frame.tracker = tracker.latest();
  return frame;
}

}  // namespace reachstim::session
