#include "tests/devices/sciencemode1/fake_rehastim1.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <bit>

namespace reachstim::sciencemode1::testing {

namespace {

using Clock = std::chrono::steady_clock;

// The frame's 7-bit groups as one MSB-first bit string; fields are read back from it in order.
class BitReader {
 public:
  explicit BitReader(const std::vector<std::uint8_t>& bytes) {
    for (std::uint8_t b : bytes) {
      for (int i = 6; i >= 0; --i) {
        bits_.push_back((b >> i) & 1);
      }
    }
  }
  unsigned take(int n) {
    unsigned v = 0;
    for (int i = 0; i < n; ++i) {
      v = (v << 1) | bits_.at(pos_++);
    }
    return v;
  }

 private:
  std::vector<int> bits_;
  std::size_t pos_ = 0;
};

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
    for (ssize_t i = 0; i < n; ++i) {
      const std::uint8_t b = buf[i];
      if (b & 0x80) {
        if (!pending.empty()) {
          ++malformed_;  // a new start byte inside a frame: the previous one was cut short
        }
        pending.assign(1, b);
      } else if (pending.empty()) {
        ++malformed_;  // a continuation byte without a start byte
        continue;
      } else {
        pending.push_back(b);
      }
      const auto ident = static_cast<Command>((pending[0] >> 5) & 3);
      std::size_t expected = 1;
      {
        std::lock_guard lock(mutex_);
        expected = ident == Command::Init     ? 6
                   : ident == Command::Update ? 1 + 3 * static_cast<std::size_t>(std::max(listChannels_, 1))
                   : ident == Command::Stop   ? 1
                                              : 4;
      }
      if (pending.size() == expected) {
        const std::vector<std::uint8_t> frame = pending;
        pending.clear();
        handle(frame);
      }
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

void FakeRehastim1::handle(const std::vector<std::uint8_t>& bytes) {
  Frame frame;
  frame.received = Clock::now();
  frame.bytes = bytes;
  frame.command = static_cast<Command>((bytes[0] >> 5) & 3);
  BitReader r(bytes);
  r.take(2);  // ident
  const unsigned check = r.take(frame.command == Command::Init ? 3 : 5);
  std::lock_guard lock(mutex_);
  bool accepted = true;  // what the device would say
  switch (frame.command) {
    case Command::Init: {
      const unsigned n = r.take(3), stim = r.take(8), lf = r.take(8);
      r.take(2);
      const unsigned group = r.take(5), main = r.take(11);
      frame.valid = check == (n + stim + lf + group + main) % 8 && stim != 0;
      listChannels_ = frame.valid ? std::popcount(stim) : listChannels_;
      accepted = frame.valid;
      break;
    }
    case Command::Update: {
      unsigned sum = 0;
      for (int c = 0; c < std::max(listChannels_, 1); ++c) {
        ChannelPulse p;
        p.group = static_cast<PulseGroup>(r.take(2));
        r.take(3);
        p.pulse_width_us = static_cast<int>(r.take(9));
        p.current_mA = static_cast<int>(r.take(7));
        sum += static_cast<unsigned>(p.group) + p.pulse_width_us + p.current_mA;
        frame.pulses.push_back(p);
      }
      frame.valid = check == sum % 32;
      accepted = frame.valid && listChannels_ > 0;
      if (listChannels_ == 0) {
        ++updatesWhileStopped_;
      }
      break;
    }
    case Command::Stop:
      frame.valid = check == 0;
      listChannels_ = 0;
      break;
    case Command::SinglePulse: {
      const unsigned number = r.take(3);
      r.take(2);
      ChannelPulse p;
      p.pulse_width_us = static_cast<int>(r.take(9));
      p.current_mA = static_cast<int>(r.take(7));
      frame.pulses.push_back(p);
      frame.valid = check == (number + p.pulse_width_us + p.current_mA) % 32;
      accepted = frame.valid;
      break;
    }
  }
  if (!frame.valid) {
    ++malformed_;
  }
  lastReceived_[static_cast<int>(frame.command)] = frame.received;
  const int n = perKind_[static_cast<int>(frame.command)]++;
  frames_.push_back(frame);
  const Reply reply = script_ ? script_(frame.command, n) : Reply::Ack;
  const auto ident = static_cast<std::uint8_t>(static_cast<unsigned>(frame.command) << 6);
  const std::uint8_t ack = ident | (accepted ? 1 : 0);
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
