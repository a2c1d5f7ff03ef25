#include "tests/support/fake_serial_device.h"

#include <poll.h>
#include <unistd.h>

namespace reachstim::support {

FakeSerialDevice::FakeSerialDevice(std::chrono::milliseconds late_delay)
    : lateDelay_us_(late_delay.count() * 1000) {
  if (auto pty = serial::PseudoTerminal::open()) {
    pty_ = std::move(pty.value());
  }  // else ok() says so
}

FakeSerialDevice::~FakeSerialDevice() {
  stopServing();
}

void FakeSerialDevice::startServing() {
  if (pty_.isOpen()) {
    thread_ = std::thread([this] { serve(); });
  }
}

void FakeSerialDevice::stopServing() {
  quit_ = true;
  if (thread_.joinable()) {
    thread_.join();
  }
}

void FakeSerialDevice::inject(const Bytes& bytes) {
  std::lock_guard lock(mutex_);
  toInject_.insert(toInject_.end(), bytes.begin(), bytes.end());
}

void FakeSerialDevice::vanish() {
  vanish_ = true;
  while (!vanished_ && thread_.joinable()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void FakeSerialDevice::writeLate(const Bytes& bytes) {
  late_.emplace_back(Clock::now() + std::chrono::microseconds(lateDelay_us_.load()), bytes);
}

void FakeSerialDevice::serve() {
  while (!quit_) {
    if (vanish_) {
      pty_.closeMaster();
      vanished_ = true;
      return;
    }
    {
      std::lock_guard lock(mutex_);
      if (!toInject_.empty()) {
        write(toInject_);
        toInject_.clear();
      }
    }
    onTick(Clock::now());
    for (auto it = late_.begin(); it != late_.end();) {
      if (Clock::now() >= it->first) {
        write(it->second);
        ++lateWritten_;
        it = late_.erase(it);
      } else {
        ++it;
      }
    }
    pollfd p{pty_.master(), POLLIN, 0};
    if (::poll(&p, 1, 1) <= 0 || !(p.revents & POLLIN)) {
      continue;
    }
    std::uint8_t buf[512];
    const ssize_t n = ::read(pty_.master(), buf, sizeof buf);
    if (n > 0) {
      onBytes({buf, static_cast<std::size_t>(n)});
    }
  }
}

}  // namespace reachstim::support
