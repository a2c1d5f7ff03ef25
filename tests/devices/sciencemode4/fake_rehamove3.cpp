#include "tests/devices/sciencemode4/fake_rehamove3.h"

namespace reachstim::sciencemode4::testing {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kWatchdog = std::chrono::milliseconds(2000);

// Ml_update's data read field by field (SCIENCEMODE.md 7.4), independent of the encoder.
bool parseUpdate(const Bytes& d, Received& r) {
  if (d.empty()) {
    return false;
  }
  std::size_t i = 1;
  for (int ch = 0; ch < kDeviceChannels; ++ch) {
    if (!((d[0] >> ch) & 1U)) {
      continue;
    }
    if (i + 3 > d.size()) {
      return false;
    }
    const int points = (d[i] >> 4) + 1;
    const int period = (d[i + 1] << 8 | d[i + 2]) >> 1;
    i += 3;
    std::vector<Point> pts;
    for (int p = 0; p < points; ++p) {
      if (i + 4 > d.size()) {
        return false;
      }
      const int t = (d[i] << 4) | (d[i + 1] >> 4);
      const int c = ((d[i + 1] & 0x0F) << 6) | (d[i + 2] >> 2);
      pts.push_back({t, (c - 300) / 2.0});
      i += 4;
    }
    r.channels.emplace_back(ch + 1, pts);
    r.periods_ms.push_back(period / 2.0);
  }
  return i == d.size();
}

}  // namespace

FakeRehamove3::FakeRehamove3() : FakeSerialDevice(std::chrono::milliseconds(50)) {
  startServing();
}

FakeRehamove3::~FakeRehamove3() {
  stopServing();
}

void FakeRehamove3::setScript(Script script) {
  std::lock_guard lock(mutex_);
  script_.set(std::move(script));
}

void FakeRehamove3::setChannelState(int channel, ChannelState state) {
  std::lock_guard lock(mutex_);
  states_[channel - 1] = static_cast<std::uint8_t>(state);
}

std::vector<Received> FakeRehamove3::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

int FakeRehamove3::count(Command command) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const Received& r : received_) {
    n += r.command == command ? 1 : 0;
  }
  return n;
}

void FakeRehamove3::onTick(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (stimulating_ && now - lastAlive_ > kWatchdog) {
    stimulating_ = false;  // the device's own watchdog
    ++watchdogExpiries_;
  }
}

void FakeRehamove3::onBytes(std::span<const std::uint8_t> bytes) {
  finder_.feed(bytes);
  while (auto frame = finder_.take()) {
    handle(*frame);
  }
}

void FakeRehamove3::handle(const Frame& frame) {
  Received r;
  r.command = frame.command;
  r.packet_number = frame.packet_number;
  r.data = frame.data;
  std::lock_guard lock(mutex_);
  std::uint8_t result = 0;
  Bytes extra;  // after the result byte
  switch (frame.command) {
    case Command::MlInit:
      initialised_ = true;
      break;
    case Command::MlUpdate:
      if (!parseUpdate(frame.data, r)) {
        result = static_cast<std::uint8_t>(ResultCode::ParameterError);
      } else if (!initialised_) {
        result = static_cast<std::uint8_t>(ResultCode::NotInitialized);
        ++updatesWhileStopped_;
      } else {
        stimulating_ = !r.channels.empty();
        lastAlive_ = Clock::now();
      }
      break;
    case Command::MlStop:
      initialised_ = false;
      stimulating_ = false;
      break;
    case Command::MlGetCurrentData: {
      lastAlive_ = Clock::now();
      std::uint8_t active = 0;
      for (const Received& prev : received_) {
        if (prev.command == Command::MlUpdate) {
          active = prev.data.empty() ? 0 : prev.data[0];
        }
      }
      extra = {4, static_cast<std::uint8_t>(stimulating_ ? active : 0)};
      for (int i = 0; i < kDeviceChannels; i += 2) {
        extra.push_back(static_cast<std::uint8_t>(states_[i] | (states_[i + 1] << 4)));
      }
      break;
    }
    default:
      break;
  }
  received_.push_back(std::move(r));
  const Answer answer = script_.next(frame.command);
  if (answer.reply == Reply::Refuse) {
    result = answer.result;
    extra.clear();
  }
  Bytes data{result};
  data.insert(data.end(), extra.begin(), extra.end());
  const Bytes ack = encodeFrame(frame.packet_number, ackOf(frame.command), data).value();
  switch (answer.reply) {
    case Reply::Ack:
    case Reply::Refuse:
      write(ack);
      break;
    case Reply::Silent:
      break;
    case Reply::Late:
      writeLate(ack);
      break;
    case Reply::GarbageThenAck: {
      Bytes out{0x00, 0x0F, 0x55, 0x81, 0x42};
      out.insert(out.end(), ack.begin(), ack.end());
      write(out);
      break;
    }
    case Reply::Truncated: {
      Bytes out(ack.begin(), ack.begin() + static_cast<std::ptrdiff_t>(ack.size() / 2));
      out.insert(out.end(), ack.begin(), ack.end());
      write(out);
      break;
    }
    case Reply::BitFlipped: {
      Bytes out = ack;
      out[10] ^= 0x08;  // the command byte: the CRC no longer matches
      write(out);
      break;
    }
  }
}

}  // namespace reachstim::sciencemode4::testing
