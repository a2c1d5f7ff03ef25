#pragma once
// The RehaStim 1 over ScienceMode 1 (docs/SCIENCEMODE.md section 5): four channels in continuous channel
// list mode at 25 Hz, one update per send(), each acknowledged by one byte.
//
// Threads: the serial port belongs to one I/O thread of this object, which does every read and write
// (QSerialPort is not thread-safe and must stay in the thread that created it). The other threads hand
// work over: send() (tick thread) posts one update into a one-slot mailbox and waits, at most the
// acknowledgement timeout, for its answer; stopAll() (any thread) sets a flag and wakes the I/O thread.
// The handoff is a mutex held only to copy a packet or a flag, never during I/O. The I/O thread takes a
// pending stop before a pending update, so a Stop is never queued behind more than the update already on
// the wire (at most one timeout, 20 ms). The thread and the hand-off are serial::IoThread and
// serial::ReplyMailbox, shared with the RehaMove 3; this class adds the protocol.
//
// Safety: the device keeps repeating the last parameters every period until told otherwise, so every
// error (a negative or missing acknowledgement, a refused charge, a port error) is followed by a Stop;
// the next send() initialises the channel list again. SM1 reports nothing else, not even its own
// emergency button (the device switches off): a silent device shows up as missing acknowledgements,
// send() returns false and the supervisor latches after max_missed_acks.

#include "devices/interfaces/stimulator.h"
#include "devices/sciencemode1/sm1_protocol.h"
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

namespace reachstim::sciencemode1 {

// The acknowledgement wait of one update. The tick has 40 ms; the reply needs the 13-byte update at
// 115200 baud 8N2 (1.2 ms), the device's 2 ms, and the FTDI latency timer (1 ms when set, 16 ms by
// default). 20 ms covers even the default timer and leaves half of the tick for everything else.
inline constexpr int kDefaultAckTimeout_ms = 20;

struct Rehastim1Options {
  std::string port;  // serial device path, e.g. /dev/ttyUSB0
  int ack_timeout_ms = kDefaultAckTimeout_ms;
  int init_timeout_ms = 200;  // the first initialisation, while opening
  // Refused above these (before encoding); the supervisor checks the same limits first.
  MuscleArray max_charge_uC{63.5, 63.5, 63.5, 63.5};
};

// Every command sent and what came back. sent == acked + nacked + missing once the I/O thread is idle.
struct AckCounts {
  std::uint64_t sent = 0;     // commands written (init, update, stop)
  std::uint64_t acked = 0;    // positive acknowledgements
  std::uint64_t nacked = 0;   // negative acknowledgements
  std::uint64_t missing = 0;  // no acknowledgement within the timeout
  std::uint64_t stray = 0;    // bytes that acknowledged nothing we waited for (late, garbage)
  std::uint64_t stops = 0;    // Stop commands written
  std::uint64_t refused = 0;  // send() calls refused before encoding
};

class Rehastim1Stimulator final : public Stimulator {
 public:
  // Opens and configures the port (115200 8N2, RTS/CTS), asks for the 1 ms latency timer and sends the
  // channel list initialisation; the error says which step failed. Any thread but the tick; blocks up
  // to init_timeout_ms.
  static Result<std::unique_ptr<Rehastim1Stimulator>> open(const Rehastim1Options& options);
  // Sends Stop (waiting up to one timeout for its acknowledgement) and closes the port. Not the tick.
  ~Rehastim1Stimulator() override;

  // Tick thread only. Maps each charge to pulse width and current (paper 2.3, rounded down to the device
  // steps), sends one update and waits up to ack_timeout_ms; true only on a positive acknowledgement.
  // False at once after a disconnect. Real-time safe in the normal case (no allocation, bounded wait);
  // a refused charge allocates its error message.
  bool send(const MuscleArray& charge_uC) override;
  // Any thread; real-time safe (sets a flag). The Stop goes out from the I/O thread within one timeout.
  void stopAll() override;
  // Any thread; not real-time safe. "RehaStim 1 on PORT", plus a disconnect or the last refusal.
  std::string description() const override;

  // Any thread; real-time safe.
  AckCounts counts() const;
  std::optional<StimulatorAcks> acknowledgements() const override {
    const AckCounts c = counts();
    return StimulatorAcks{c.sent, c.acked, c.nacked, c.missing};
  }
  bool connected() const override { return io_.connected(); }
  // Tick thread only. The pulses of the last update, per Muscle (what was sent, after rounding).
  const std::array<ChannelPulse, kMuscleCount>& lastSent() const { return lastSent_; }

 private:
  // What came back for one update: the acknowledgement, and whether the update went out at all (not
  // when the initialisation before it failed).
  struct Outcome {
    Ack ack = Ack::Unknown;
    bool update_sent = false;
  };

  explicit Rehastim1Stimulator(const Rehastim1Options& options);
  // The I/O thread: sends the first initialisation, answers `opened`, then serves the mailbox.
  void session(QSerialPort& port, std::promise<std::string>& opened);
  void refuse(const std::string& why);

  const Rehastim1Options options_;
  std::array<ChannelPulse, kMuscleCount> lastSent_{};
  struct Counters {
    std::atomic<std::uint64_t> sent{0}, acked{0}, nacked{0}, missing{0}, stray{0}, stops{0}, refused{0};
  } counters_;
  serial::ReplyMailbox<Packet, Outcome> mailbox_;  // under io_.mutex()
  serial::IoThread io_;                            // last: its thread ends before the rest goes
};

}  // namespace reachstim::sciencemode1
