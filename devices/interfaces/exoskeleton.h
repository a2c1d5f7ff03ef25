#pragma once
// The 3-DoF passive exoskeleton: joint encoders and one electromagnetic brake per joint (paper 2.2).

#include "engine/common/arm.h"

namespace reachstim {

struct ExoskeletonReading {
  JointArray angles{};         // rad
  bool valid = false;          // false when the encoders could not be read
  BrakeArray brakes_locked{};  // reported brake state
  // When the encoders were sampled (device clock, s); a frozen device repeats it. -1: the device has no
  // clock, and the reader's time is used.
  double sample_time_s = -1.0;
};

class Exoskeleton {
 public:
  virtual ~Exoskeleton() = default;
  Exoskeleton() = default;
  Exoskeleton(const Exoskeleton&) = delete;
  Exoskeleton& operator=(const Exoskeleton&) = delete;

  // Real-time thread only; real-time safe.
  virtual ExoskeletonReading read() = 0;
  // true = lock. Real-time thread only; real-time safe.
  virtual void setBrakes(const BrakeArray& lock) = 0;
  // Locks every brake at once: the emergency stop's immediate path (EmergencyStop::raise() on the
  // requesting thread), ahead of the tick's own setBrakes(). A later setBrakes() overrides it.
  // Any thread (concurrently with the tick); real-time safe; never blocks.
  virtual void lockAllBrakes() = 0;
  // false once the device is gone (its port vanished); a device without a link is always there. Any
  // thread; real-time safe.
  virtual bool connected() const { return true; }
};

}  // namespace reachstim
