#pragma once
// The RehaMove 3 (and the P24, the same mid level) over ScienceMode 4 (docs/SCIENCEMODE.md section 7):
// the device times the pulses itself; ReachStim sends Ml_update only when a channel's pulse changes, and
// Ml_get_current_data (the per-channel states) every keepalive_ms, inside the device's 2 s watchdog.
//
// Threads: as the RehaStim 1 backend (SCIENCEMODE.md 5.6): one I/O thread owns the QSerialPort and does
// every read and write; send() (tick thread) posts its pulses into a one-slot mailbox and waits at most the
// acknowledgement timeout; stopAll() (any thread) sets a flag and wakes the I/O thread, which abandons the
// acknowledgement it is waiting for (polled every millisecond) and sends Ml_stop at once. The thread and
// the hand-off are serial::IoThread and serial::ReplyMailbox; this class adds the protocol and keep-alive.
//
// Safety: every command has an acknowledgement timeout; answers are matched by packet number (mod 64)
// and command. Anything but a positive acknowledgement is followed by Ml_stop, and the next send()
// initialises again. The device's own reports of the patient side (electrode error, pulse timeout, low
// current, in any acknowledgement or in the channel states) are a safety stop: Ml_stop, and send()
// returns false from then on, with description() saying in plain words what to check. A vanished port
// (resource error, end of file) is a disconnect: the port is closed and send() returns false at once.

#include "devices/interfaces/stimulator.h"
#include "devices/sciencemode4/sm4_protocol.h"
#include "devices/serial/io_thread.h"
#include "devices/serial/reply_mailbox.h"
#include "engine/common/result.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <future>
#include <memory>
#include <string>

class QSerialPort;

namespace reachstim::sciencemode4 {

// At 3 Mbaud an update of four channels (about 70 bytes) takes 0.3 ms; the device answers within about
// 1 ms; an FTDI latency timer adds up to 16 ms unless set to 1 ms. 20 ms covers the default timer and
// leaves half of the 40 ms tick.
inline constexpr int kDefaultAckTimeout_ms = 20;
inline constexpr int kDefaultKeepalive_ms = 1500;  // the device stops after 2 s without update or data

struct Rehamove3Options {
  std::string port;  // serial device path, e.g. /dev/ttyUSB0 (RehaMove 3) or /dev/ttyACM0 (P24)
  int ack_timeout_ms = kDefaultAckTimeout_ms;
  int init_timeout_ms = 500;                // Ml_init switches the high voltage on
  int keepalive_ms = kDefaultKeepalive_ms;  // 2000 or more lets the watchdog stop it (logged; tests only)
  // Refused above these (before encoding); the supervisor checks the same limits first.
  MuscleArray max_charge_uC{63.5, 63.5, 63.5, 63.5};
};

// Every command sent and what came back. sent == acked + nacked + missing once the I/O thread is idle.
struct AckCounts {
  std::uint64_t sent = 0;        // commands written
  std::uint64_t acked = 0;       // positive acknowledgements (result 0, our packet number)
  std::uint64_t nacked = 0;      // acknowledgements with another result
  std::uint64_t missing = 0;     // none within the timeout, or abandoned for a stop
  std::uint64_t stray = 0;       // valid frames that answered nothing we waited for (late, unsolicited)
  std::uint64_t rejected = 0;    // frames the finder dropped (cut, bit flips) and bytes outside frames
  std::uint64_t updates = 0;     // Ml_update written
  std::uint64_t keepalives = 0;  // Ml_get_current_data written
  std::uint64_t stops = 0;       // Ml_stop written
  std::uint64_t refused = 0;     // send() calls refused before encoding
};

class Rehamove3Stimulator final : public Stimulator {
 public:
  // Opens the port (3 000 000 baud 8N2, RTS/CTS, each setting checked), asks for the 1 ms latency timer,
  // and sends Ml_init; the error says which step failed. Not the tick; blocks up to init_timeout_ms.
  static Result<std::unique_ptr<Rehamove3Stimulator>> open(const Rehamove3Options& options);
  // Sends Ml_stop (waiting up to one timeout for its acknowledgement) and closes the port. Not the tick.
  ~Rehamove3Stimulator() override;

  // Tick thread only. Each charge as a biphasic pulse (paper 2.3 split, rounded down to 1 us and 0.5 mA);
  // an Ml_update only when a pulse changed (or the last exchange failed), waiting up to ack_timeout_ms.
  // True while the device acknowledged the pulses now running and its last keep-alive; false after a
  // missing or negative acknowledgement, a refused charge, a safety stop or a disconnect (at once).
  // Real-time safe in the normal case (no allocation, bounded wait); a refusal allocates its message.
  bool send(const MuscleArray& charge_uC) override;
  // Any thread; real-time safe (sets a flag). Ml_stop goes out from the I/O thread at once.
  void stopAll() override;
  // Any thread; not real-time safe. "RehaMove 3 on PORT", plus a disconnect, a safety stop or a refusal.
  std::string description() const override;

  // Any thread; real-time safe.
  AckCounts counts() const;
  bool connected() const override { return io_.connected(); }
  // Whether the device reported an electrode error, a pulse timeout or a low current (a safety stop).
  bool deviceFault() const { return fault_.load(std::memory_order_acquire); }
  // Tick thread only. The pulse per Muscle of the last send().
  const std::array<Pulse, kMuscleCount>& lastSent() const { return lastSent_; }

 private:
  enum class Reply { Positive, Negative, Missing };
  using Pulses = std::array<Pulse, kReachstimChannels>;

  explicit Rehamove3Stimulator(const Rehamove3Options& options);
  struct Io;  // the I/O thread's side, in the .cpp
  // The I/O thread: Ml_init, answers `opened`, then serves the mailbox and the keep-alive.
  void session(QSerialPort& port, std::promise<std::string>& opened);
  void refuse(const std::string& why);
  void raiseFault(const std::string& message);

  const Rehamove3Options options_;
  std::atomic<bool> fault_{false};
  std::array<Pulse, kMuscleCount> lastSent_{};

  // Under io_.mutex().
  bool running_ = false;  // the device acknowledged `runningPulses_` and nothing failed since
  Pulses runningPulses_{};

  struct Counters {
    std::atomic<std::uint64_t> sent{0}, acked{0}, nacked{0}, missing{0}, stray{0}, rejected{0}, updates{0},
        keepalives{0}, stops{0}, refused{0};
  } counters_;
  serial::ReplyMailbox<Pulses, Reply> mailbox_;  // under io_.mutex()
  serial::IoThread io_;                          // last: its thread ends before the rest goes
};

}  // namespace reachstim::sciencemode4
