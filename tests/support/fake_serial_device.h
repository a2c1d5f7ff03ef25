#pragma once
// What the tests' fake devices (tests/devices/sciencemode*/fake_*) share: the master side of a
// pseudo-terminal served by their own thread, and the scripted misbehaviour of a device on it. The
// serving loop writes what the test injected, runs the device's timers (onTick), writes the late replies
// that are due, and hands what arrived on the line to the device (onBytes); vanish() pulls the cable. The
// protocol, the device's state and the record of what arrived stay with each fake.
//
// Threads: the serving thread calls onTick()/onBytes() and may write()/writeLate(); the public members
// are for any thread. A fake calls startServing() at the end of its constructor and stopServing() at the
// start of its destructor, so that the thread never runs on a half-built or half-destroyed fake.

#include "devices/serial/pseudo_terminal.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace reachstim::support {

class FakeSerialDevice {
 public:
  using Clock = std::chrono::steady_clock;
  using Bytes = std::vector<std::uint8_t>;

  FakeSerialDevice(const FakeSerialDevice&) = delete;
  FakeSerialDevice& operator=(const FakeSerialDevice&) = delete;

  bool ok() const { return pty_.isOpen(); }
  const std::string& path() const { return pty_.path(); }  // the slave device, for QSerialPort

  // How long a late reply (writeLate) waits.
  void setLateDelay(std::chrono::milliseconds delay) { lateDelay_us_ = delay.count() * 1000; }
  // Bytes for the line, written by the serving thread at once (unsolicited garbage, a device report).
  void inject(const Bytes& bytes);
  // Closes the master side, as if the USB cable were pulled; returns once closed.
  void vanish();
  // How many late replies went out.
  int lateWritten() const { return lateWritten_.load(); }

 protected:
  explicit FakeSerialDevice(std::chrono::milliseconds late_delay);
  virtual ~FakeSerialDevice();

  void startServing();
  void stopServing();

  // The serving thread: the device's own timers, before the line is read (every millisecond or so).
  virtual void onTick(Clock::time_point /*now*/) {}
  // The serving thread: bytes that arrived on the line.
  virtual void onBytes(std::span<const std::uint8_t> bytes) = 0;

  // The serving thread: a reply now, and one after the late delay.
  void write(const Bytes& bytes) { serial::writeAll(pty_.master(), bytes); }
  void writeLate(const Bytes& bytes);

 private:
  void serve();

  serial::PseudoTerminal pty_;
  std::thread thread_;
  std::atomic<bool> quit_{false};
  std::atomic<bool> vanish_{false};
  std::atomic<bool> vanished_{false};
  std::atomic<long long> lateDelay_us_;
  std::atomic<int> lateWritten_{0};
  std::vector<std::pair<Clock::time_point, Bytes>> late_;  // the serving thread's

  std::mutex mutex_;
  Bytes toInject_;  // under mutex_
};

// A fake's script: the answer to the n-th command (0-based) of each kind, `Answer{}` (acknowledge) when no
// script is set. Guarded by its fake's lock.
template <class Command, class Answer>
class DeviceScript {
 public:
  using Fn = std::function<Answer(Command command, int n)>;
  void set(Fn fn) { fn_ = std::move(fn); }
  Answer next(Command command) {
    const int n = seen_[static_cast<int>(command)]++;
    return fn_ ? fn_(command, n) : Answer{};
  }

 private:
  Fn fn_;
  std::map<int, int> seen_;
};

}  // namespace reachstim::support
