#pragma once
// A fake RehaMove 3 (ScienceMode 4 mid level) on the master side of a pseudo-terminal, for the backend's
// tests. It frames with the protocol unit's encodeFrame and FrameFinder (checked against the test vectors
// in tst_sm4_protocol), decodes Ml_update's channel blocks itself, keeps the device's state (updates
// before Ml_init are refused with "not initialised"; stimulation stops when 2 s pass without Ml_update or
// Ml_get_current_data, the device's watchdog) and answers each command as its script says. A pty carries
// no parity and no modem lines, so nothing here exercises parity or RTS/CTS.
//
// Threads: its own thread serves the pty; the accessors are for any thread.

#include "devices/sciencemode4/sm4_protocol.h"

#include "devices/serial/pseudo_terminal.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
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

class FakeRehamove3 {
 public:
  struct Answer {
    Reply reply = Reply::Ack;
    std::uint8_t result = 0;  // for Refuse
  };
  // The reply to the n-th command (0-based) of each kind; the default acknowledges.
  using Script = std::function<Answer(Command command, int n)>;

  FakeRehamove3();
  ~FakeRehamove3();
  FakeRehamove3(const FakeRehamove3&) = delete;
  FakeRehamove3& operator=(const FakeRehamove3&) = delete;

  bool ok() const { return pty_.isOpen(); }
  const std::string& path() const { return pty_.path(); }

  void setScript(Script script);
  void setLateDelay(std::chrono::milliseconds delay) { lateDelay_us_ = delay.count() * 1000; }
  // The state the device reports for channel 1..8 in Ml_get_current_data (ChannelState values).
  void setChannelState(int channel, ChannelState state);
  void inject(const Bytes& bytes);
  void vanish();  // closes the master side, as if the cable were pulled

  std::vector<Received> received() const;
  int count(Command command) const;
  bool stimulating() const { return stimulating_.load(); }
  int watchdogExpiries() const { return watchdogExpiries_.load(); }
  int updatesWhileStopped() const { return updatesWhileStopped_.load(); }
  int lateWritten() const { return lateWritten_.load(); }

 private:
  void serve();
  void handle(const Frame& frame, std::vector<std::pair<std::chrono::steady_clock::time_point, Bytes>>& late);

  serial::PseudoTerminal pty_;
  std::thread thread_;
  std::atomic<bool> quit_{false}, vanish_{false}, vanished_{false}, stimulating_{false};
  std::atomic<long long> lateDelay_us_{50000};
  std::atomic<int> watchdogExpiries_{0}, updatesWhileStopped_{0}, lateWritten_{0};

  mutable std::mutex mutex_;  // guards the members below
  Script script_;
  std::vector<Received> received_;
  Bytes toInject_;
  std::uint8_t states_[kDeviceChannels] = {};
  int perKind_[128] = {};
  bool initialised_ = false;
  std::chrono::steady_clock::time_point lastAlive_;
};

}  // namespace reachstim::sciencemode4::testing
