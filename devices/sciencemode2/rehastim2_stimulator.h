#pragma once
// The RehaStim 2 over ScienceMode 2 (docs/SCIENCEMODE.md section 6): four channels in channel list mode
// at 25 Hz, one update per send(), every command acknowledged by a packet carrying its packet number.
//
// Threads: the serial port belongs to one I/O thread of this object, which does every read and write
// (QSerialPort is not thread-safe). The I/O thread never waits for one answer at a time: it writes a
// command at once and keeps it among the outstanding ones until its acknowledgement (matched by packet
// number) or its timeout, meanwhile reading whatever the device sends unasked (its Init, a
// StimulationError). send() (tick thread) puts the update into a one-slot mailbox, wakes the I/O thread
// and returns without waiting; stopAll() (any thread) sets a flag and wakes it. The mailbox's mutex is
// held only to copy pulses and flags, never during I/O; a Stop goes out at once, whatever is outstanding.
// The thread, the flags and the disconnect are serial::IoThread's; this class adds the protocol.
//
// Acknowledgements: the device answers within 100 ms (on average under 20 ms), longer than a tick can
// wait, so send() reports what is known when it is called: false after a negative or missing
// acknowledgement (no answer within ack_timeout_ms, default 100 ms) until a later update is
// acknowledged again, so a silent device gives consecutive false returns and the supervisor latches.
//
// Safety: every negative or missing acknowledgement and every refused charge is followed by Stop, and
// the next update initialises the list again. The device's own reports are safety stops for good: a
// StimulationError (emergency switch, electrode, stimulation module) or an Init in mid-session (its
// watchdog expired: it stopped stimulating) makes every later send() false, and description() says
// what happened in words for the therapist. A vanished port (resource, read or write error, or no
// valid packet from the device for device_silence_ms while commands wait) is a disconnect: port closed.
// Keep-alive: the I/O thread sends Watchdog whenever nothing went to the device for keepalive_ms.

#include "devices/interfaces/stimulator.h"
#include "devices/sciencemode2/sm2_protocol.h"
#include "devices/serial/io_thread.h"
#include "engine/common/result.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <future>
#include <memory>
#include <string>

class QSerialPort;

namespace reachstim::sciencemode2 {

struct Rehastim2Options {
  std::string port;              // serial device path, e.g. /dev/ttyUSB0
  int ack_timeout_ms = 100;      // the device's MaxResponseTime (SCIENCEMODE.md 6.5)
  int init_timeout_ms = 1600;    // waiting for the device's Init while opening (it repeats every 500 ms)
  int keepalive_ms = 800;        // Watchdog after this much silence towards the device (its limit: 1200)
  int device_silence_ms = 1000;  // no valid packet for this long while commands wait: disconnected
  // Refused above these (before encoding); the supervisor checks the same limits first.
  MuscleArray max_charge_uC{63.5, 63.5, 63.5, 63.5};
};

// What went out and what came back. sent == acked + nacked + missing + outstanding.
struct Sm2Counts {
  std::uint64_t sent = 0;          // commands that expect an acknowledgement (init, update, stop)
  std::uint64_t acked = 0;         // positive acknowledgements
  std::uint64_t nacked = 0;        // acknowledgements with an error result (or UnknownCommand)
  std::uint64_t missing = 0;       // no acknowledgement within the timeout
  std::uint64_t late = 0;          // acknowledgements of a command already counted missing
  std::uint64_t stray = 0;         // valid packets nothing waited for
  std::uint64_t bad_frames = 0;    // frames with a wrong checksum, length or stuffing (FrameFinder)
  std::uint64_t garbage = 0;       // bytes outside any frame
  std::uint64_t watchdogs = 0;     // Watchdog packets sent
  std::uint64_t device_inits = 0;  // Init packets from the device (answered)
  std::uint64_t stops = 0;         // StopChannelListMode sent
  std::uint64_t refused = 0;       // send() calls refused before encoding
};

class Rehastim2Stimulator final : public Stimulator {
 public:
  // Opens the port (460800 8E1, no flow control; SCIENCEMODE.md 6.1), asks for the 1 ms latency timer,
  // waits for the device's Init and answers it, then initialises the channel list; the error says which
  // step failed. Any thread but the tick; blocks up to init_timeout_ms + ack_timeout_ms.
  static Result<std::unique_ptr<Rehastim2Stimulator>> open(const Rehastim2Options& options);
  // Sends Stop (waiting up to one timeout for its acknowledgement) and closes the port. Not the tick.
  ~Rehastim2Stimulator() override;

  // Tick thread only. Maps each charge to pulse width and current (paper 2.3, rounded down to the device
  // steps), hands the update to the I/O thread and returns at once: false after a device fault, a
  // disconnect, a refused charge, or a negative or missing acknowledgement not yet followed by a
  // positive one. Real-time safe in the normal case (no allocation, no wait but the mailbox's mutex);
  // a refused charge allocates its message.
  bool send(const MuscleArray& charge_uC) override;
  // Any thread; real-time safe. The Stop is written by the I/O thread at once (it is woken).
  void stopAll() override;
  // Any thread; not real-time safe. "RehaStim 2 on PORT", or the fault in the therapist's words.
  std::string description() const override;

  // Any thread; real-time safe.
  Sm2Counts counts() const;
  bool connected() const override { return io_.connected(); }
  // True after a StimulationError or a device restart: send() stays false until the backend is reopened.
  bool faulted() const { return faulted_.load(std::memory_order_acquire); }
  // Tick thread only. The pulses of the last update, per Muscle (what was sent, after rounding).
  const std::array<ChannelPulse, kMuscleCount>& lastSent() const { return lastSent_; }

 private:
  explicit Rehastim2Stimulator(const Rehastim2Options& options);
  class Io;  // the I/O thread's side (the port, the outstanding commands), in the .cpp
  // The I/O thread: the handshake, answers `opened`, then serves the mailbox.
  void session(QSerialPort& port, std::promise<std::string>& opened);
  void refuse(const std::string& why);

  const Rehastim2Options options_;
  std::atomic<bool> faulted_{false};
  std::atomic<bool> healthy_{true};  // no negative or missing acknowledgement since the last positive one
  std::array<ChannelPulse, kMuscleCount> lastSent_{};

  // The mailbox, under io_.mutex().
  std::array<ChannelPulse, kMuscleCount> job_{};  // in channel order
  bool hasJob_ = false;
  std::string fault_;  // the device's own report, in the therapist's words

  struct Counters {
    std::atomic<std::uint64_t> sent{0}, acked{0}, nacked{0}, missing{0}, late{0}, stray{0}, bad_frames{0},
        garbage{0}, watchdogs{0}, device_inits{0}, stops{0}, refused{0};
  } counters_;
  serial::IoThread io_;  // last: its thread ends before the rest goes
};

}  // namespace reachstim::sciencemode2
