#include "tests/devices/sciencemode1/fake_rehastim1.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace reachstim::sciencemode1::testing {

namespace {

using Clock = std::chrono::steady_clock;

void writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      return;
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

FakeRehastim1::FakeRehastim1() {
  termios raw{};
  cfmakeraw(&raw);
  char name[128] = {};
  if (::openpty(&master_, &slave_, name, &raw, nullptr) != 0) {
    master_ = slave_ = -1;
    return;
  }
  path_ = name;
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  thread_ = std::thread([this] { serve(); });
}

FakeRehastim1::~FakeRehastim1() {
  quit_ = true;
  if (thread_.joinable()) {
    thread_.join();
  }
  if (master_ >= 0) {
    ::close(master_);
  }
  if (slave_ >= 0) {
    ::close(slave_);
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
      ::close(master_);
      master_ = -1;
      vanished_ = true;
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (!toInject_.empty()) {
        writeAll(master_, toInject_);
        toInject_.clear();
      }
    }
    for (auto it = late.begin(); it != late.end();) {
      if (Clock::now() >= it->first) {
        writeAll(master_, {it->second});
        ++lateWritten_;
        it = late.erase(it);
      } else {
        ++it;
      }
    }
    pollfd p{master_, POLLIN, 0};
    if (::poll(&p, 1, 1) <= 0 || !(p.revents & POLLIN)) {
      continue;
    }
    std::uint8_t buf[256];
    const ssize_t n = ::read(master_, buf, sizeof buf);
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
    writeAll(master_, {received.ack});  // the device refuses what was cut short (SCIENCEMODE.md 5.8)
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
      writeAll(master_, {ack});
      break;
    case Reply::Nack:
      writeAll(master_, {ident});
      break;
    case Reply::Silent:
      break;
    case Reply::Late:
      lateQueue_.push_back(ack);
      break;
    case Reply::GarbageThenAck: {
      std::vector<std::uint8_t> out = garbage;
      out.push_back(ack);
      writeAll(master_, out);
      break;
    }
    case Reply::GarbageOnly:
      writeAll(master_, garbage);
      break;
  }
}

}  // namespace reachstim::sciencemode1::testing
