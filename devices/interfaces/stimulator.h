#pragma once
// A current-controlled NMES stimulator with one channel per muscle (paper section 2.3).
// Lifecycle (STYLE.md 3): constructed = connected with outputs off; only send() stimulates.

#include "engine/common/arm.h"

#include <cstdint>
#include <optional>
#include <string>

namespace reachstim {

// ReachStim's channel mapping on every stimulator: channel N (1..4) stimulates the muscle of index N-1
// in engine/common/arm.h order (biceps 1, anterior deltoid 2, posterior deltoid 3, medial deltoid 4),
// as the RehaStim 1 backend's channelOf() does. Any thread.
constexpr std::optional<Muscle> muscleOnChannel(int channel) {
  if (channel < 1 || channel > static_cast<int>(kMuscleCount)) {
    return std::nullopt;
  }
  return kAllMuscles[static_cast<std::size_t>(channel - 1)];
}

// What came back for the commands a device acknowledges one by one. Once the device is idle,
// sent == acked + nacked + missing.
struct StimulatorAcks {
  std::uint64_t sent = 0;     // commands written (initialisation, update, stop)
  std::uint64_t acked = 0;    // positive acknowledgements
  std::uint64_t nacked = 0;   // negative acknowledgements
  std::uint64_t missing = 0;  // no acknowledgement within the timeout
};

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
  // The acknowledgement counts of a device that acknowledges every command; nullopt for one that
  // does not count them (the virtual patient). Any thread; real-time safe.
  virtual std::optional<StimulatorAcks> acknowledgements() const { return std::nullopt; }
  // false once the device is gone (its port vanished); a device without a link is always there. Any
  // thread; real-time safe.
  virtual bool connected() const { return true; }
};

}  // namespace reachstim
