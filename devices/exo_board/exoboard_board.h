#pragma once
// The board side of docs/EXOBOARD_PROTOCOL.md: what the exoskeleton's microcontroller does, written once
// so the emulator (`reachstim-cli emulate`) and the tests run the same rules the firmware must follow:
// a Sample every 10 ms, brake commands applied and acknowledged, and all brakes locked when the host's
// frames stop for 100 ms. BoardLogic is the rules without threads or I/O (time and bytes are passed in);
// BoardFdRunner drives it on a file descriptor (a serial port or a pseudo-terminal master). No Qt.
//
// Threads: BoardLogic belongs to one thread. BoardFdRunner runs the logic and the hardware callbacks on
// its own thread; its public methods may be called from any other thread.

#include "devices/exo_board/exoboard_protocol.h"
#include "devices/interfaces/exoskeleton.h"
#include "engine/common/arm.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <thread>

namespace reachstim::exoboard {

struct EncoderReading {
  JointArray angles_rad{};
  std::array<bool, kJointCount> fault{};  // the encoder of joint j could not be read
};

// What the board is attached to: the encoders and the brake drivers (hardware, or a simulation).
class BoardHardware {
 public:
  virtual ~BoardHardware() = default;
  // The board's thread, once per sample period.
  virtual EncoderReading readEncoders() = 0;
  // The board's thread, whenever the driven state changes (and once at start: all locked).
  virtual void driveBrakes(const BrakeArray& lock) = 0;
};

// An Exoskeleton (the virtual patient, for the emulator) as the board's hardware. Its read() and
// setBrakes() are then called on the board's thread, which must be the only thread calling them. An
// invalid reading is reported as a fault of every joint.
class ExoskeletonBoardHardware final : public BoardHardware {
 public:
  explicit ExoskeletonBoardHardware(Exoskeleton& exoskeleton) : exoskeleton_(exoskeleton) {}
  EncoderReading readEncoders() override;
  void driveBrakes(const BrakeArray& lock) override { exoskeleton_.setBrakes(lock); }

 private:
  Exoskeleton& exoskeleton_;
};

struct BoardOptions {
  std::uint32_t sample_period_us = 10'000;  // 100 Hz
  std::uint32_t host_timeout_us = 100'000;  // all brakes locked after this long without a host frame
  std::uint16_t firmware_version = 0x0100;
};

struct BoardCounters {
  std::uint64_t samples_sent = 0;
  std::uint64_t frames_received = 0;  // good frames from the host
  std::uint64_t heartbeats_received = 0;
  std::uint64_t brake_commands = 0;
  std::uint64_t unknown_frames = 0;  // good CRC, but a type or payload the board does not take
  std::uint64_t host_timeouts = 0;   // times the watchdog locked the brakes
  std::uint64_t tx_dropped_frames = 0;
  DecoderCounters decoder;
};

class BoardLogic {
 public:
  // Called with each encoded frame to transmit; owner's thread.
  using Transmit = std::function<void(std::span<const std::uint8_t>)>;

  BoardLogic(BoardHardware& hardware, const BoardOptions& options, Transmit transmit);

  // Owner's thread. Power-up: brakes locked, Hello sent, first Sample due now.
  void start(std::uint64_t now_us);
  // Owner's thread. Bytes from the host.
  void receive(std::span<const std::uint8_t> bytes, std::uint64_t now_us);
  // Owner's thread. Sends the Sample when due and runs the watchdog; call it by nextDeadline().
  void poll(std::uint64_t now_us);
  // Owner's thread. When poll() has something to do next (board clock, us).
  std::uint64_t nextDeadline_us() const;

  // Owner's thread. A board whose stream stops (a fault to inject; the rest keeps running).
  void setStreaming(bool on) { streaming_ = on; }
  void countTxDrop() { ++counters_.tx_dropped_frames; }
  const BoardCounters& counters() const { return counters_; }
  std::uint8_t brakesDriven() const { return driven_; }
  bool hostTimedOut() const { return forcedLock_; }

 private:
  void handle(const Frame& frame, std::uint64_t now_us);
  void drive(std::uint8_t lockMask);
  void send(const Frame& frame);
  void sendHello();

  BoardHardware& hardware_;
  const BoardOptions options_;
  Transmit transmit_;
  StreamDecoder decoder_;
  BoardCounters counters_;
  std::uint16_t txSequence_ = 0;
  std::uint64_t nextSample_us_ = 0;
  std::uint64_t lastHostFrame_us_ = 0;
  bool hostSeen_ = false;
  bool forcedLock_ = true;  // the watchdog holds all brakes locked (also at power-up)
  bool streaming_ = true;
  std::uint8_t driven_ = 0x07;
};

// Runs a BoardLogic on `fd` on its own thread (poll(2), non-blocking writes; a full line drops the frame
// and counts it). The board clock starts at 0 when start() is called. Does not own the fd.
class BoardFdRunner {
 public:
  BoardFdRunner(int fd, BoardHardware& hardware, const BoardOptions& options = {});
  ~BoardFdRunner();
  BoardFdRunner(const BoardFdRunner&) = delete;
  BoardFdRunner& operator=(const BoardFdRunner&) = delete;

  // Any thread. start() sets the fd non-blocking and starts the thread; stop() joins it (within ~10 ms).
  void start();
  void stop();
  // Any thread. See BoardLogic::setStreaming.
  void setStreaming(bool on);
  // Any thread. Snapshots.
  BoardCounters counters() const;
  std::uint8_t brakesDriven() const;
  bool hostTimedOut() const;

 private:
  void run();
  std::uint64_t now_us() const;

  int fd_;
  BoardLogic logic_;
  mutable std::mutex mutex_;  // guards logic_ between the runner thread and the snapshots
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::int64_t epoch_ns_ = 0;
};

}  // namespace reachstim::exoboard
