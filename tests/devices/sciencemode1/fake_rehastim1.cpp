#include "tests/devices/sciencemode1/fake_rehastim1.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace reachstim::sciencemode1::testing {

namespace {

using serial::writeAll;

using Clock = std::chrono::steady_clock;

}  // namespace

FakeRehastim1::FakeRehastim1() {
  auto pty = serial::PseudoTerminal::open();
  if (!pty) {
    return;  // ok() says so
  }
  pty_ = std::move(pty.value());
  thread_ = std::thread([this] { serve(); });
}

FakeRehastim1::~FakeRehastim1() {
  quit_ = true;
  if (thread_.joinable()) {
    thread_.join();
  }
}

void FakeRehastim1::setScript(Script script) {
  std::lock_guard lock(mutex_);
  script_ = std::move(script);
}

void FakeRehastim1::inject(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard lock(mutex_);
  toInject_.insert(toInject_.end(), bytes.begin(), bytes.end());
}

void FakeRehastim1::vanish() {
  vanish_ = true;
  while (!vanished_ && thread_.joinable()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::vector<Frame> FakeRehastim1::frames() const {
  std::lock_guard lock(mutex_);
  return frames_;
}

int FakeRehastim1::count(Command command) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const Frame& f : frames_) {
    n += f.command == command ? 1 : 0;
  }
  return n;
}

std::chrono::steady_clock::time_point FakeRehastim1::lastReceived(Command command) const {
  std::lock_guard lock(mutex_);
  return lastReceived_[static_cast<int>(command)];
}

void FakeRehastim1::serve() {
  std::vector<std::uint8_t> pending;  // bytes of the frame being received
  std::vector<std::pair<Clock::time_point, std::uint8_t>> late;
  for (;;) {
    if (quit_) {
      return;
    }
    if (vanish_) {
      pty_.closeMaster();
      vanished_ = true;
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (!toInject_.empty()) {
        writeAll(pty_.master(), toInject_);
        toInject_.clear();
      }
    }
    for (auto it = late.begin(); it != late.end();) {
      if (Clock::now() >= it->first) {
        writeAll(pty_.master(), {it->second});
        ++lateWritten_;
        it = late.erase(it);
      } else {
        ++it;
      }
    }
    pollfd p{pty_.master(), POLLIN, 0};
    if (::poll(&p, 1, 1) <= 0 || !(p.revents & POLLIN)) {
      continue;
    }
    std::uint8_t buf[256];
    const ssize_t n = ::read(pty_.master(), buf, sizeof buf);
    if (n > 0) {
      const long long strayBefore = device_.counters().stray_bytes;
      device_.receive({buf, static_cast<std::size_t>(n)},
                      [this](const Sm1Device::Received& received) { handle(received); });
      malformed_ += static_cast<int>(device_.counters().stray_bytes - strayBefore);
    }
    std::lock_guard lock(mutex_);
    if (!lateQueue_.empty()) {
      for (std::uint8_t b : lateQueue_) {
        late.emplace_back(Clock::now() + std::chrono::microseconds(lateDelay_us_.load()), b);
      }
      lateQueue_.clear();
    }
  }
}

void FakeRehastim1::handle(const Sm1Device::Received& received) {
  if (received.truncated || !received.decoded.valid) {
    ++malformed_;
  }
  if (received.truncated) {
    writeAll(pty_.master(), {received.ack});  // the device refuses what was cut short (SCIENCEMODE.md 5.8)
    return;
  }
  Frame frame;
  frame.received = Clock::now();
  frame.bytes.assign(received.bytes.begin(), received.bytes.end());
  frame.command = received.decoded.command;
  frame.valid = received.decoded.valid;
  frame.pulses.assign(
      received.decoded.pulses.begin(),
      received.decoded.pulses.begin() + static_cast<std::ptrdiff_t>(received.decoded.pulse_count));
  if (frame.command == Command::Update && !device_.running()) {
    ++updatesWhileStopped_;
  }
  std::lock_guard lock(mutex_);
  lastReceived_[static_cast<int>(frame.command)] = frame.received;
  const int n = perKind_[static_cast<int>(frame.command)]++;
  frames_.push_back(frame);
  const Reply reply = script_ ? script_(frame.command, n) : Reply::Ack;
  const auto ident = static_cast<std::uint8_t>(static_cast<unsigned>(frame.command) << 6);
  const std::uint8_t ack = received.ack;                      // what the device would say
  const std::vector<std::uint8_t> garbage{0x55, 0x43, 0x7F};  // none is an acknowledgement of anything sent
  switch (reply) {
    case Reply::Ack:
      writeAll(pty_.master(), {ack});
      break;
    case Reply::Nack:
      writeAll(pty_.master(), {ident});
      break;
    case Reply::Silent:
      break;
    case Reply::Late:
      lateQueue_.push_back(ack);
      break;
    case Reply::GarbageThenAck: {
      std::vector<std::uint8_t> out = garbage;
      out.push_back(ack);
      writeAll(pty_.master(), out);
      break;
    }
    case Reply::GarbageOnly:
      writeAll(pty_.master(), garbage);
      break;
  }
}

}  // namespace reachstim::sciencemode1::testing
