#include "tests/devices/sciencemode2/fake_rehastim2.h"

#include <array>

namespace reachstim::sciencemode2::testing {

namespace {

using Clock = std::chrono::steady_clock;

// Its own framing, written from the protocol description and not shared with the unit under test: a
// table-driven CRC-8 (polynomial 0x07), stuffing of F0, 0F and 81 as 81 and the byte XOR 55.
constexpr std::array<std::uint8_t, 256> crcTable() {
  std::array<std::uint8_t, 256> t{};
  for (int i = 0; i < 256; ++i) {
    std::uint8_t c = static_cast<std::uint8_t>(i);
    for (int k = 0; k < 8; ++k) {
      c = static_cast<std::uint8_t>((c & 0x80) ? (c << 1) ^ 0x07 : c << 1);
    }
    t[i] = c;
  }
  return t;
}
constexpr auto kCrc = crcTable();

std::uint8_t crc(const std::vector<std::uint8_t>& bytes) {
  std::uint8_t c = 0;
  for (std::uint8_t b : bytes) {
    c = kCrc[c ^ b];
  }
  return c;
}

bool special(std::uint8_t b) {
  return b == 0xF0 || b == 0x0F || b == 0x81;
}

std::vector<std::uint8_t> frame(std::uint8_t number, std::uint8_t command,
                                const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> body;
  std::vector<std::uint8_t> plain{number, command};
  plain.insert(plain.end(), data.begin(), data.end());
  for (std::uint8_t b : plain) {
    if (special(b)) {
      body.push_back(0x81);
      body.push_back(b ^ 0x55);
    } else {
      body.push_back(b);
    }
  }
  std::vector<std::uint8_t> out{0xF0, 0x81, static_cast<std::uint8_t>(crc(body) ^ 0x55), 0x81,
                                static_cast<std::uint8_t>(body.size() ^ 0x55)};
  out.insert(out.end(), body.begin(), body.end());
  out.push_back(0x0F);
  return out;
}

}  // namespace

FakeRehastim2::FakeRehastim2(std::chrono::milliseconds init_interval, std::chrono::milliseconds watchdog)
    : FakeSerialDevice(std::chrono::milliseconds(300)), initInterval_(init_interval), watchdog_(watchdog) {
  startServing();
}

FakeRehastim2::~FakeRehastim2() {
  stopServing();
}

void FakeRehastim2::setScript(Script script) {
  std::lock_guard lock(mutex_);
  script_.set(std::move(script));
}

void FakeRehastim2::stimulationError(int code) {
  std::lock_guard lock(mutex_);
  listChannels_ = 0;
  inject(frame(deviceNumber_++, 38, {static_cast<std::uint8_t>(static_cast<std::int8_t>(code))}));
}

std::vector<ReceivedPacket> FakeRehastim2::packets() const {
  std::lock_guard lock(mutex_);
  return packets_;
}

int FakeRehastim2::count(std::uint8_t command) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const ReceivedPacket& p : packets_) {
    n += p.command == command ? 1 : 0;
  }
  return n;
}

std::vector<std::array<int, 3>> FakeRehastim2::lastPulses() const {
  std::lock_guard lock(mutex_);
  return lastPulses_;
}

void FakeRehastim2::onTick(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  if (connected_ && now - lastValid_ > watchdog_) {
    // The watchdog (SCIENCEMODE.md 6.5): stop stimulating, reset the modes, ask for a host again.
    connected_ = false;
    listChannels_ = 0;
    ++watchdogExpiries_;
    nextInit_ = now;
  }
  if (!connected_ && sendsInit_ && now >= nextInit_) {
    lastInitNumber_ = deviceNumber_;
    write(frame(deviceNumber_++, 1, {1}));
    ++initsSent_;
    nextInit_ = now + initInterval_;
  }
}

void FakeRehastim2::onBytes(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) {
    if (inFrame_ && (body_.size() == 1 || body_.size() == 3)) {
      body_.push_back(b);  // the checksum's or length's value byte: any value
    } else if (b == 0xF0) {
      if (inFrame_) {
        ++malformed_;
      }
      inFrame_ = true;
      body_.clear();
    } else if (!inFrame_) {
      ++malformed_;
    } else if (b == 0x0F) {
      inFrame_ = false;
      handle(body_);
    } else {
      body_.push_back(b);
    }
  }
}

void FakeRehastim2::handle(const std::vector<std::uint8_t>& body) {
  if (body.size() < 6 || body[0] != 0x81 || body[2] != 0x81) {
    ++malformed_;
    return;
  }
  const std::vector<std::uint8_t> stuffed(body.begin() + 4, body.end());
  if ((body[3] ^ 0x55) != stuffed.size() || (body[1] ^ 0x55) != crc(stuffed)) {
    ++malformed_;
    return;
  }
  std::vector<std::uint8_t> plain;
  for (std::size_t i = 0; i < stuffed.size(); ++i) {
    if (stuffed[i] == 0x81 && i + 1 < stuffed.size()) {
      plain.push_back(stuffed[++i] ^ 0x55);
    } else if (stuffed[i] == 0x81 || special(stuffed[i])) {
      ++malformed_;
      return;
    } else {
      plain.push_back(stuffed[i]);
    }
  }
  if (plain.size() < 2) {
    ++malformed_;
    return;
  }
  ReceivedPacket packet{plain[0], plain[1], {plain.begin() + 2, plain.end()}, Clock::now()};
  std::lock_guard lock(mutex_);
  lastValid_ = Clock::now();  // any valid packet resets the watchdog
  packets_.push_back(packet);
  const Reply how = script_.next(packet.command);
  const auto& d = packet.data;
  switch (packet.command) {
    case 2:  // InitAck
      connected_ = d.size() == 1 && d[0] == 0;
      return;
    case 4:  // Watchdog: no answer
      return;
    case 30: {  // InitChannelListMode
      const bool valid = d.size() == 7 && d[1] != 0 && (d[2] & ~d[1]) == 0 && d[0] <= 7;
      int channels = 0;
      for (int c = 0; valid && c < 8; ++c) {
        channels += (d[1] >> c) & 1;
      }
      if (valid && how != Reply::Nack) {
        listChannels_ = channels;
        pulsing_ = false;
      }
      reply(packet.number, 31, {static_cast<std::uint8_t>(valid ? 0 : -2)}, how);
      return;
    }
    case 32: {  // StartChannelListMode
      const int channels = listChannels_;
      if (channels == 0) {
        ++wrongMode_;
        reply(packet.number, 33, {static_cast<std::uint8_t>(-3)}, how);
        return;
      }
      const bool valid = d.size() == 4 * static_cast<std::size_t>(channels);
      if (valid && how != Reply::Nack) {
        lastPulses_.clear();
        bool any = false;
        for (int c = 0; c < channels; ++c) {
          lastPulses_.push_back({d[4 * c], (d[4 * c + 1] << 8) | d[4 * c + 2], d[4 * c + 3]});
          any = any || (lastPulses_.back()[1] > 0 && lastPulses_.back()[2] > 0);
        }
        pulsing_ = any;
      }
      reply(packet.number, 33, {static_cast<std::uint8_t>(valid ? 0 : -2)}, how);
      return;
    }
    case 34:  // StopChannelListMode
      listChannels_ = 0;
      reply(packet.number, 35, {0}, how);
      return;
    default:
      reply(packet.number, 3, {}, how);  // UnknownCommand
      return;
  }
}

void FakeRehastim2::reply(std::uint8_t number, std::uint8_t command, std::vector<std::uint8_t> data,
                          Reply how) {
  if (how == Reply::Nack && !data.empty()) {
    data[0] = static_cast<std::uint8_t>(-2);
  }
  std::vector<std::uint8_t> f = frame(number, command, data);
  switch (how) {
    case Reply::Ack:
    case Reply::Nack:
      break;
    case Reply::Silent:
      return;
    case Reply::Late:
      writeLate(f);
      return;
    case Reply::GarbageThenAck:
      f.insert(f.begin(), {0x00, 0x55, 0x0F, 0x81, 0x13});
      break;
    case Reply::Truncated:
      f.resize(f.size() / 2);
      break;
    case Reply::BitFlipped:
      f[5] ^= 0x02;  // the packet number (never special for the numbers the tests use)
      break;
  }
  write(f);
}

}  // namespace reachstim::sciencemode2::testing
