#pragma once
// A fake RehaStim 2 on the master side of a pseudo-terminal, for the backend's tests. It frames,
// stuffs and checks the CRC with its own code (independent of the protocol unit under test), and
// behaves as the protocol document describes the device: it sends Init every init interval (500 ms)
// until an InitAck answers it; once connected, a valid packet must arrive at least every watchdog time
// (1.2 s), else it stops stimulating, resets its modes and sends Init again; an update before the
// channel list initialisation is answered "wrong mode"; a StimulationError stops the list. Each command
// is answered as its script says. A pty carries no parity and no modem lines: nothing here exercises
// 8E1.
//
// Threads: its own thread serves the pty (support::FakeSerialDevice); the accessors are for any thread.

#include "tests/support/fake_serial_device.h"

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace reachstim::sciencemode2::testing {

enum class Reply {
  Ack,             // the acknowledgement the device would send, at once
  Nack,            // result -2 (parameter error) at once
  Silent,          // nothing
  Late,            // the acknowledgement after the late delay
  GarbageThenAck,  // bytes outside any frame, then the acknowledgement
  Truncated,       // the first half of the acknowledgement, and nothing more
  BitFlipped,      // the acknowledgement with one bit flipped in its packet number
};

struct ReceivedPacket {
  std::uint8_t number = 0;
  std::uint8_t command = 0;
  std::vector<std::uint8_t> data;                  // unstuffed
  std::chrono::steady_clock::time_point received;  // when its stop byte was read
};

class FakeRehastim2 final : public support::FakeSerialDevice {
 public:
  // The script decides the reply to the n-th command (0-based) of each id; the default acknowledges.
  using Script = std::function<Reply(std::uint8_t command, int n)>;

  explicit FakeRehastim2(std::chrono::milliseconds init_interval = std::chrono::milliseconds(500),
                         std::chrono::milliseconds watchdog = std::chrono::milliseconds(1200));
  ~FakeRehastim2() override;

  void setScript(Script script);
  // Sends StimulationError with `code` (-1 emergency switch, -2 electrode, -3 module) and stops the list.
  void stimulationError(int code);
  // Whether it sends Init while not connected (a device that is off or not in ScienceMode does not).
  void setSendsInit(bool sends) { sendsInit_ = sends; }

  std::vector<ReceivedPacket> packets() const;
  int count(std::uint8_t command) const;
  int malformed() const { return malformed_.load(); }
  bool connected() const { return connected_.load(); }
  // The list runs and an update with pulses was accepted since its initialisation.
  bool stimulating() const { return listChannels_.load() > 0 && pulsing_.load(); }
  int initsSent() const { return initsSent_.load(); }
  int lastInitNumber() const { return lastInitNumber_.load(); }
  int watchdogExpiries() const { return watchdogExpiries_.load(); }
  int updatesRefusedWrongMode() const { return wrongMode_.load(); }
  // The pulses of the last accepted update: per list channel, {mode, pulse width us, current mA}.
  std::vector<std::array<int, 3>> lastPulses() const;

 private:
  void onTick(Clock::time_point now) override;  // the watchdog and the Init repetition
  void onBytes(std::span<const std::uint8_t> bytes) override;
  void handle(const std::vector<std::uint8_t>& body);  // between start and stop byte
  void reply(std::uint8_t number, std::uint8_t command, std::vector<std::uint8_t> data, Reply how);

  const std::chrono::milliseconds initInterval_;
  const std::chrono::milliseconds watchdog_;
  std::atomic<int> malformed_{0};
  std::atomic<bool> connected_{false};
  std::atomic<int> listChannels_{0};
  std::atomic<bool> pulsing_{false};
  std::atomic<int> initsSent_{0};
  std::atomic<int> lastInitNumber_{-1};
  std::atomic<bool> sendsInit_{true};
  std::atomic<int> watchdogExpiries_{0};
  std::atomic<int> wrongMode_{0};
  // The serving thread's.
  std::vector<std::uint8_t> body_;
  bool inFrame_ = false;
  Clock::time_point nextInit_ = Clock::now();

  mutable std::mutex mutex_;  // guards the members below
  support::DeviceScript<std::uint8_t, Reply> script_;
  std::vector<ReceivedPacket> packets_;
  std::vector<std::array<int, 3>> lastPulses_;
  std::uint8_t deviceNumber_ = 0;
  Clock::time_point lastValid_ = Clock::now();
};

}  // namespace reachstim::sciencemode2::testing
