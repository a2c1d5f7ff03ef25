#pragma once
// A fake RehaStim 1 on the master side of a pseudo-terminal, for the backend's tests and benchmark. What
// arrives goes through the production device side (devices/sciencemode1/sm1_device.h, the emulator's
// too), which decodes the fields, checks framing and checksums and keeps the device's state (updates
// before an initialisation are refused, as the device would); the fake records every command and answers
// it as its script says ("Ack": what the device answers). The decoder is tested on its own against the
// golden bytes (tst_sm1_device), so it is no copy of the encoder under test. A pty carries no parity and no
// modem lines, so nothing here exercises parity or RTS/CTS.
//
// Threads: its own thread serves the pty (support::FakeSerialDevice); the accessors are for any thread.

#include "devices/sciencemode1/sm1_device.h"
#include "tests/support/fake_serial_device.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace reachstim::sciencemode1::testing {

enum class Reply {
  Ack,             // the device's acknowledgement at once (positive unless it refuses the command)
  Nack,            // negative acknowledgement at once
  Silent,          // nothing
  Late,            // positive acknowledgement after lateDelay
  GarbageThenAck,  // three bytes that acknowledge nothing, then the positive acknowledgement
  GarbageOnly,     // the three bytes only
};

struct Frame {
  Command command = Command::Stop;
  std::vector<std::uint8_t> bytes;
  bool valid = false;                // framing and checksum as specified
  std::vector<ChannelPulse> pulses;  // Update: per listed channel; SinglePulse: one
  // When its last byte was read from the line.
  std::chrono::steady_clock::time_point received;
};

class FakeRehastim1 final : public support::FakeSerialDevice {
 public:
  // The script decides the reply to the n-th command (0-based) of each kind; the default acknowledges.
  using Script = std::function<Reply(Command command, int n)>;

  FakeRehastim1();
  ~FakeRehastim1() override;

  void setScript(Script script);

  std::vector<Frame> frames() const;
  int count(Command command) const;
  // When the newest frame of `command` arrived (its last byte read); the epoch before the first.
  std::chrono::steady_clock::time_point lastReceived(Command command) const;
  int malformed() const { return malformed_.load(); }
  int updatesWhileStopped() const { return updatesWhileStopped_.load(); }

 private:
  void onBytes(std::span<const std::uint8_t> bytes) override;
  void handle(const Sm1Device::Received& received);  // the serving thread

  Sm1Device device_;  // the serving thread only
  std::atomic<int> malformed_{0};
  std::atomic<int> updatesWhileStopped_{0};

  mutable std::mutex mutex_;  // guards the members below
  support::DeviceScript<Command, Reply> script_;
  std::vector<Frame> frames_;
  std::chrono::steady_clock::time_point lastReceived_[4] = {};
};

}  // namespace reachstim::sciencemode1::testing
