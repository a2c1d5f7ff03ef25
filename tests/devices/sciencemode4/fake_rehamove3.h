#pragma once
// A fake RehaMove 3 (ScienceMode 4 mid level) on the master side of a pseudo-terminal, for the backend's
// tests. It frames with the protocol unit's encodeFrame and FrameFinder (checked against the test vectors
// in tst_sm4_protocol), decodes Ml_update's channel blocks itself, keeps the device's state (updates
// before Ml_init are refused with "not initialised"; stimulation stops when 2 s pass without Ml_update or
// Ml_get_current_data, the device's watchdog) and answers each command as its script says. A pty carries
// no parity and no modem lines, so nothing here exercises parity or RTS/CTS.
//
// Threads: its own thread serves the pty (support::FakeSerialDevice); the accessors are for any thread.

#include "devices/sciencemode4/sm4_frame_finder.h"
#include "devices/sciencemode4/sm4_protocol.h"
#include "tests/support/fake_serial_device.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace reachstim::sciencemode4::testing {

enum class Reply {
  Ack,             // result 0 (or what the device state says) at once
  Refuse,          // the script's result code at once
  Silent,          // nothing
  Late,            // the acknowledgement after lateDelay
  GarbageThenAck,  // bytes that are no frame, then the acknowledgement
  Truncated,       // the first half of the acknowledgement, then the whole one
  BitFlipped,      // the acknowledgement with one bit flipped, nothing else
};

struct Received {
  Command command = Command::GeneralError;
  int packet_number = 0;
  Bytes data;
  std::vector<std::pair<int, std::vector<Point>>> channels;  // Ml_update: (channel 1.., points)
  std::vector<double> periods_ms;                            // Ml_update: per channel block
};

class FakeRehamove3 final : public support::FakeSerialDevice {
 public:
  struct Answer {
    Reply reply = Reply::Ack;
    std::uint8_t result = 0;  // for Refuse
  };
  // The reply to the n-th command (0-based) of each kind; the default acknowledges.
  using Script = std::function<Answer(Command command, int n)>;

  FakeRehamove3();
  ~FakeRehamove3() override;

  void setScript(Script script);
  // The state the device reports for channel 1..8 in Ml_get_current_data (ChannelState values).
  void setChannelState(int channel, ChannelState state);

  std::vector<Received> received() const;
  int count(Command command) const;
  bool stimulating() const { return stimulating_.load(); }
  int watchdogExpiries() const { return watchdogExpiries_.load(); }
  int updatesWhileStopped() const { return updatesWhileStopped_.load(); }

 private:
  void onTick(Clock::time_point now) override;  // the device's watchdog
  void onBytes(std::span<const std::uint8_t> bytes) override;
  void handle(const Frame& frame);

  FrameFinder finder_;  // the serving thread's
  std::atomic<bool> stimulating_{false};
  std::atomic<int> watchdogExpiries_{0}, updatesWhileStopped_{0};

  mutable std::mutex mutex_;  // guards the members below
  support::DeviceScript<Command, Answer> script_;
  std::vector<Received> received_;
  std::uint8_t states_[kDeviceChannels] = {};
  bool initialised_ = false;
  Clock::time_point lastAlive_;
};

}  // namespace reachstim::sciencemode4::testing
