#pragma once
// A fake RehaStim 1 on the master side of a pseudo-terminal, for the backend's tests and benchmark. It
// decodes what arrives with its own bit unpacker (independent of the encoder under test), checks the
// framing and checksums, keeps the device's state (updates before an initialisation are refused, as the
// device would) and answers each command as its script says. A pty carries no parity and no modem
// lines, so nothing here exercises parity or RTS/CTS.
//
// Threads: its own thread serves the pty; the accessors are for any thread.

#include "devices/sciencemode1/sm1_protocol.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace reachstim::sciencemode1::testing {

enum class Reply {
  Ack,             // positive acknowledgement at once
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

class FakeRehastim1 {
 public:
  // The script decides the reply to the n-th command (0-based) of each kind; the default acknowledges.
  using Script = std::function<Reply(Command command, int n)>;

  FakeRehastim1();
  ~FakeRehastim1();
  FakeRehastim1(const FakeRehastim1&) = delete;
  FakeRehastim1& operator=(const FakeRehastim1&) = delete;

  bool ok() const { return master_ >= 0; }
  const std::string& path() const { return path_; }  // the slave device, for QSerialPort

  void setScript(Script script);
  void setLateDelay(std::chrono::milliseconds delay) { lateDelay_us_ = delay.count() * 1000; }
  // Writes raw bytes to the line now (unsolicited garbage).
  void inject(const std::vector<std::uint8_t>& bytes);
  // Closes the master side, as if the USB cable were pulled; returns once closed.
  void vanish();

  std::vector<Frame> frames() const;
  int count(Command command) const;
  // When the newest frame of `command` arrived (its last byte read); the epoch before the first.
  std::chrono::steady_clock::time_point lastReceived(Command command) const;
  int malformed() const { return malformed_.load(); }
  int updatesWhileStopped() const { return updatesWhileStopped_.load(); }
  int lateWritten() const { return lateWritten_.load(); }

 private:
  void serve();
  void handle(const std::vector<std::uint8_t>& frame);

  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<bool> vanish_{false};
  std::atomic<bool> vanished_{false};
  std::atomic<long long> lateDelay_us_{50000};
  std::atomic<int> malformed_{0};
  std::atomic<int> updatesWhileStopped_{0};
  std::atomic<int> lateWritten_{0};

  mutable std::mutex mutex_;  // guards the members below
  Script script_;
  std::vector<Frame> frames_;
  std::vector<std::uint8_t> toInject_;
  std::vector<std::uint8_t> lateQueue_;  // late replies handle() leaves for serve() to schedule
  int perKind_[4] = {0, 0, 0, 0};
  std::chrono::steady_clock::time_point lastReceived_[4] = {};
  int listChannels_ = 0;  // channels of the initialised list; 0 = not initialised
};

}  // namespace reachstim::sciencemode1::testing
