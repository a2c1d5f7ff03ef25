#pragma once
// A current-controlled NMES stimulator with one channel per muscle (paper section 2.3).
// Lifecycle (STYLE.md 3): constructed = connected with outputs off; only send() stimulates.

#include "engine/common/arm.h"

#include <string>

namespace reachstim {

class Stimulator {
 public:
  virtual ~Stimulator() = default;
  Stimulator() = default;
  Stimulator(const Stimulator&) = delete;
  Stimulator& operator=(const Stimulator&) = delete;

  // Sends one pulse charge per channel (uC) for the coming 40 ms; returns whether the device
  // acknowledged. Called from the real-time thread only; real-time safe.
  virtual bool send(const MuscleArray& charge_uC) = 0;
  // Zero output on all channels at once. Any thread; real-time safe; never fails silently.
  virtual void stopAll() = 0;
  // Human-readable device state for the therapist ("virtual patient", "RehaStim on /dev/ttyUSB0").
  virtual std::string description() const = 0;
};

}  // namespace reachstim
