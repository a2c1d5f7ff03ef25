#pragma once
// The exoskeleton as ReachStim sees it when the encoders and brakes sit behind the microcontroller board
// of docs/EXOBOARD_PROTOCOL.md, on a serial port (QSerialPort).
//
// Threads: the port belongs to a private I/O thread (a QThread with its own event loop) that reads and
// decodes frames, sends the host heartbeat every 20 ms, and sends and retries brake commands. It hands
// the newest sample to the tick through a LatestValue (lock-free, wait-free) and takes the tick's brake
// request from an atomic. The tick thread therefore never waits for I/O: read() is a few atomic loads
// and a clock read; setBrakes() is an atomic store plus, only when the request changes, one
// non-blocking write(2) of 8 bytes to an eventfd that wakes the I/O thread (bounded: it cannot block,
// and fails only if the counter would overflow, which the I/O thread's drain prevents). Because the
// heartbeat comes from the I/O thread, a hung host process stops it and the board locks the brakes.
// lockAllBrakes() (the emergency stop's immediate path, any thread) is the same atomic store and wake:
// the I/O thread sends the brake-lock command as soon as it wakes, not at the next tick.
// open() and the destructor run on any thread but the tick and the I/O thread, and may block (bounded
// by HostOptions::connect_timeout_ms, resp. ~100 ms).

#include "devices/exo_board/exoboard_protocol.h"
#include "devices/interfaces/exoskeleton.h"
#include "engine/common/result.h"
#include "engine/runtime/latest_value.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

class QThread;
class QObject;

namespace reachstim::exoboard {

struct HostOptions {
  std::string port;  // a device path (/dev/ttyACM0) or a QSerialPortInfo name (ttyACM0)
  int baud_rate = 115200;
  int stale_after_ms = 50;        // read() is invalid when the newest sample arrived longer ago
  int heartbeat_period_ms = 20;   // the board locks the brakes after 100 ms without one
  int brake_retry_ms = 40;        // an unacknowledged brake command is sent again after this
  int connect_timeout_ms = 1000;  // open(): the board's Hello and the acknowledged lock by then
};

struct HostCounters {
  std::uint64_t samples = 0;
  std::uint64_t brake_commands_sent = 0;  // including retries
  std::uint64_t brake_retries = 0;
  std::uint64_t brake_acks = 0;
  std::uint16_t last_acked_sequence = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t lost_frames = 0;        // gaps in the board's sequence numbers
  std::uint64_t unknown_frames = 0;     // good CRC, but not a message the host takes (or before Hello)
  std::uint64_t board_hellos = 0;       // one per (re)start of the board, or per Hello we sent it
  std::uint64_t board_restarts = 0;     // the board's clock went backwards
  std::uint64_t tx_dropped_frames = 0;  // not written because the port's output queue was full
  std::uint8_t board_flags = 0;         // Sample::flags of the newest sample
  DecoderCounters decoder;
};

class ExoBoardHost final : public Exoskeleton {
 public:
  // Any thread but the tick; blocks up to options.connect_timeout_ms. Opens the port, exchanges Hello,
  // checks the protocol's major version and has the board acknowledge "all brakes locked".
  static Result<std::unique_ptr<ExoBoardHost>> open(const HostOptions& options);
  // Any thread but the tick and the I/O thread. Sends "all locked" (best effort) and closes the port.
  ~ExoBoardHost() override;

  // Tick thread only; real-time safe. The newest sample: angles in rad, the board's sample time in s
  // (continued from the last time after the board restarted, so it never goes backwards), the brake
  // state the board reports. valid == false when no sample arrived for more than
  // stale_after_ms, the board reports an encoder fault, or the port is gone.
  ExoskeletonReading read() override;
  // Tick thread only; real-time safe (see Threads above). true = lock.
  void setBrakes(const BrakeArray& lock) override;
  // Any thread, concurrently with the tick; real-time safe and async-signal-safe (an atomic exchange
  // and a write(2) to the eventfd). The I/O thread sends "all locked" at once.
  void lockAllBrakes() override;

  // Any thread; not real-time safe. "exoskeleton board on /dev/ttyACM0 (protocol 1.0, firmware 1.0)",
  // and why it is down when it is.
  std::string description() const;
  // Any thread; real-time safe. False once the port vanished (readings stay invalid from then on).
  bool connected() const override { return !disconnected_.load(std::memory_order_acquire); }
  // Any thread; not real-time safe.
  HostCounters counters() const;

 private:
  struct Published {
    JointArray angles_rad{};
    BrakeArray brakes_locked{};
    std::uint8_t flags = 0;
    double sample_time_s = 0.0;
    std::int64_t arrival_ns = 0;  // steady clock
  };
  class Link;  // the I/O thread's side

  explicit ExoBoardHost(const HostOptions& options);

  const HostOptions options_;
  std::unique_ptr<Link> link_;
  QThread* thread_ = nullptr;
  QObject* context_ = nullptr;  // lives in thread_; the port and timers are its children
  int wakeFd_ = -1;             // eventfd: the tick's brake request changed

  // I/O thread -> tick.
  LatestValue<Published> latest_;
  std::atomic<bool> disconnected_{false};
  // Tick (and lockAllBrakes()) -> I/O thread.
  std::atomic<std::uint8_t> wantedLock_{0x07};

  // Tick thread's own state.
  Published last_{};
  bool haveSample_ = false;

  mutable std::mutex mutex_;  // guards what the I/O thread shares with description() and counters()
  HostCounters counters_;
  std::string status_;  // "" while healthy, else why not
  Hello boardHello_{};
  bool helloReceived_ = false;
  bool compatible_ = false;
  std::atomic<bool> lockAcked_{false};
  std::atomic<bool> incompatible_{false};
};

}  // namespace reachstim::exoboard
