#include "tests/devices/sciencemode1/fake_rehastim1.h"

namespace reachstim::sciencemode1::testing {

using Clock = std::chrono::steady_clock;

FakeRehastim1::FakeRehastim1() : FakeSerialDevice(std::chrono::milliseconds(50)) {
  startServing();
}

FakeRehastim1::~FakeRehastim1() {
  stopServing();
}

void FakeRehastim1::setScript(Script script) {
  std::lock_guard lock(mutex_);
  script_.set(std::move(script));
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

void FakeRehastim1::onBytes(std::span<const std::uint8_t> bytes) {
  const long long strayBefore = device_.counters().stray_bytes;
  device_.receive(bytes, [this](const Sm1Device::Received& received) { handle(received); });
  malformed_ += static_cast<int>(device_.counters().stray_bytes - strayBefore);
}

void FakeRehastim1::handle(const Sm1Device::Received& received) {
  if (received.truncated || !received.decoded.valid) {
    ++malformed_;
  }
  if (received.truncated) {
    write({received.ack});  // the device refuses what was cut short (SCIENCEMODE.md 5.8)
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
  frames_.push_back(frame);
  const Reply reply = script_.next(frame.command);
  const auto ident = static_cast<std::uint8_t>(static_cast<unsigned>(frame.command) << 6);
  const std::uint8_t ack = received.ack;                      // what the device would say
  const std::vector<std::uint8_t> garbage{0x55, 0x43, 0x7F};  // none is an acknowledgement of anything sent
  switch (reply) {
    case Reply::Ack:
      write({ack});
      break;
    case Reply::Nack:
      write({ident});
      break;
    case Reply::Silent:
      break;
    case Reply::Late:
      writeLate({ack});
      break;
    case Reply::GarbageThenAck: {
      std::vector<std::uint8_t> out = garbage;
      out.push_back(ack);
      write(out);
      break;
    }
    case Reply::GarbageOnly:
      write(garbage);
      break;
  }
}

}  // namespace reachstim::sciencemode1::testing
