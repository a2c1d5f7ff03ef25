#include "devices/exo_board/exoboard_board.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>

namespace reachstim::exoboard {

namespace {

constexpr std::uint8_t kAllLocked = 0x07;

std::int32_t toMicroradians(double angle_rad) {
  const double urad = std::round(angle_rad * 1e6);
  if (!std::isfinite(urad)) {
    return 0;  // flagged as an encoder fault by the caller
  }
  return static_cast<std::int32_t>(std::clamp(urad, -2.0e9, 2.0e9));
}

}  // namespace

EncoderReading ExoskeletonBoardHardware::readEncoders() {
  const ExoskeletonReading reading = exoskeleton_.read();
  EncoderReading encoders;
  encoders.angles_rad = reading.angles;
  encoders.fault.fill(!reading.valid);
  return encoders;
}

BoardLogic::BoardLogic(BoardHardware& hardware, const BoardOptions& options, Transmit transmit)
    : hardware_(hardware), options_(options), transmit_(std::move(transmit)) {}

void BoardLogic::start(std::uint64_t now_us) {
  driven_ = kAllLocked;
  forcedLock_ = true;
  hardware_.driveBrakes({true, true, true});
  sendHello();
  nextSample_us_ = now_us;
}

void BoardLogic::receive(std::span<const std::uint8_t> bytes, std::uint64_t now_us) {
  decoder_.feedAll(bytes, [&](const Frame& frame) { handle(frame, now_us); });
  counters_.decoder = decoder_.counters();
}

void BoardLogic::handle(const Frame& frame, std::uint64_t now_us) {
  ++counters_.frames_received;
  // Every good frame from the host shows the host's I/O is alive (docs/EXOBOARD_PROTOCOL.md 5).
  lastHostFrame_us_ = now_us;
  hostSeen_ = true;
  switch (frame.type) {
    case MessageType::Heartbeat:
      ++counters_.heartbeats_received;
      return;
    case MessageType::Hello:
      if (parseHello(frame)) {
        sendHello();
        return;
      }
      break;
    case MessageType::BrakeCommand:
      if (auto command = parseBrakeCommand(frame)) {
        ++counters_.brake_commands;
        forcedLock_ = false;
        drive(command->lock & kAllLocked);
        send(makeFrame(BrakeAck{frame.sequence, driven_}, txSequence_++));
        return;
      }
      break;
    default:
      break;
  }
  ++counters_.unknown_frames;
}

void BoardLogic::poll(std::uint64_t now_us) {
  // (now_us < lastHostFrame_us_ only if the caller's clocks disagree: then the frame is simply fresh.)
  const bool hostAlive =
      hostSeen_ && (now_us < lastHostFrame_us_ || now_us - lastHostFrame_us_ < options_.host_timeout_us);
  if (!hostAlive && !forcedLock_) {
    forcedLock_ = true;
    ++counters_.host_timeouts;
    drive(kAllLocked);
  }
  if (now_us < nextSample_us_) {
    return;
  }
  // Skip missed periods rather than bursting samples after a stall.
  while (nextSample_us_ <= now_us) {
    nextSample_us_ += options_.sample_period_us;
  }
  if (!streaming_) {
    return;
  }
  const EncoderReading encoders = hardware_.readEncoders();
  Sample sample;
  sample.time_us = now_us;
  sample.brakes_locked = driven_;
  for (std::size_t j = 0; j < kBoardJoints; ++j) {
    sample.angle_urad[j] = toMicroradians(encoders.angles_rad[j]);
    if (encoders.fault[j] || !std::isfinite(encoders.angles_rad[j])) {
      sample.flags |= static_cast<std::uint8_t>(kFlagEncoderFault0 << j);
    }
  }
  if (forcedLock_) {
    sample.flags |= kFlagHostTimeout;
  }
  send(makeFrame(sample, txSequence_++));
  ++counters_.samples_sent;
}

std::uint64_t BoardLogic::nextDeadline_us() const {
  std::uint64_t deadline = nextSample_us_;
  if (hostSeen_ && !forcedLock_) {
    deadline = std::min<std::uint64_t>(deadline, lastHostFrame_us_ + options_.host_timeout_us);
  }
  return deadline;
}

void BoardLogic::drive(std::uint8_t lockMask) {
  if (lockMask == driven_) {
    return;
  }
  driven_ = lockMask;
  hardware_.driveBrakes({(lockMask & 1) != 0, (lockMask & 2) != 0, (lockMask & 4) != 0});
}

void BoardLogic::send(const Frame& frame) {
  const EncodedFrame encoded = encodeFrame(frame);
  transmit_(encoded.view());
}

void BoardLogic::sendHello() {
  Hello hello;
  hello.role = kRoleBoard;
  hello.sample_rate_hz =
      static_cast<std::uint16_t>(1'000'000 / std::max<std::uint32_t>(options_.sample_period_us, 1));
  hello.firmware_version = options_.firmware_version;
  send(makeFrame(hello, txSequence_++));
}

BoardFdRunner::BoardFdRunner(int fd, BoardHardware& hardware, const BoardOptions& options)
    : fd_(fd), logic_(hardware, options, [this](std::span<const std::uint8_t> bytes) {
        // Non-blocking: a full line (nobody reading) loses the frame, as a UART would.
        const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
        if (written != static_cast<ssize_t>(bytes.size())) {
          logic_.countTxDrop();
        }
      }) {}

BoardFdRunner::~BoardFdRunner() {
  stop();
}

void BoardFdRunner::start() {
  if (running_.exchange(true)) {
    return;
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  epoch_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::steady_clock::now().time_since_epoch())
                  .count();
  {
    std::lock_guard lock(mutex_);
    logic_.start(now_us());
  }
  thread_ = std::thread([this] { run(); });
}

void BoardFdRunner::stop() {
  running_ = false;
  if (thread_.joinable()) {
    thread_.join();
  }
}

void BoardFdRunner::setStreaming(bool on) {
  std::lock_guard lock(mutex_);
  logic_.setStreaming(on);
}

BoardCounters BoardFdRunner::counters() const {
  std::lock_guard lock(mutex_);
  return logic_.counters();
}

std::uint8_t BoardFdRunner::brakesDriven() const {
  std::lock_guard lock(mutex_);
  return logic_.brakesDriven();
}

bool BoardFdRunner::hostTimedOut() const {
  std::lock_guard lock(mutex_);
  return logic_.hostTimedOut();
}

std::uint64_t BoardFdRunner::now_us() const {
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::steady_clock::now().time_since_epoch())
                                  .count();
  return static_cast<std::uint64_t>((now_ns - epoch_ns_) / 1000);
}

void BoardFdRunner::run() {
  std::array<std::uint8_t, 256> buffer{};
  bool hungUp = false;  // nobody on the other end: wait by the clock instead of spinning on POLLHUP
  while (running_) {
    std::uint64_t deadline = 0;
    {
      std::lock_guard lock(mutex_);
      deadline = logic_.nextDeadline_us();
    }
    const std::uint64_t now = now_us();
    // At most 10 ms, so stop() is honoured promptly; +1 ms so poll() does not wake just before.
    const int timeout_ms =
        deadline <= now ? 0 : static_cast<int>(std::min<std::uint64_t>((deadline - now) / 1000 + 1, 10));
    pollfd pfd{fd_, POLLIN, 0};
    if (hungUp) {
      ::usleep(static_cast<useconds_t>(timeout_ms) * 1000);
    }
    const int ready = ::poll(&pfd, 1, hungUp ? 0 : timeout_ms);
    hungUp = false;
    std::lock_guard lock(mutex_);
    if (ready > 0 && (pfd.revents & POLLIN)) {
      const ssize_t got = ::read(fd_, buffer.data(), buffer.size());
      if (got > 0) {
        logic_.receive({buffer.data(), static_cast<std::size_t>(got)}, now_us());
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        hungUp = true;
      }
    } else if (ready > 0 && (pfd.revents & (POLLHUP | POLLERR))) {
      hungUp = true;
    }
    logic_.poll(now_us());
  }
}

}  // namespace reachstim::exoboard
