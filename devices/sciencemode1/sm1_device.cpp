#include "devices/sciencemode1/sm1_device.h"

#include "engine/stimulation/charge_mapping.h"

#include <algorithm>
#include <bit>

namespace reachstim::sciencemode1 {

namespace {

// The command's 7-bit groups as one MSB-first bit string (SCIENCEMODE.md 5.2); fields are read in order.
class BitReader {
 public:
  explicit BitReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  unsigned take(int bits) {
    unsigned value = 0;
    for (int i = 0; i < bits; ++i) {
      const std::size_t byte = bit_ / 7;
      const int pos = 6 - static_cast<int>(bit_ % 7);
      const unsigned b = byte < bytes_.size() ? (bytes_[byte] >> pos) & 1U : 0U;
      value = (value << 1) | b;
      ++bit_;
    }
    return value;
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t bit_ = 0;
};

Command identOf(std::uint8_t first) {
  return static_cast<Command>((first >> 5) & 3);
}

// The protocol's field ranges (SM1 doc Table 6); "" when the pulse fits.
const char* fieldProblem(const ChannelPulse& pulse) {
  if (pulse.pulse_width_us != 0 &&
      (pulse.pulse_width_us < kFieldPulseWidthMin_us || pulse.pulse_width_us > kPulseWidthMax_us)) {
    return "pulse width outside 0, 10..500 us";
  }
  if (pulse.current_mA > kFieldCurrentMax_mA) {
    return "current above 127 mA";  // 7 bits hold 127 at most: unreachable, kept for clarity
  }
  if (static_cast<unsigned>(pulse.group) > static_cast<unsigned>(PulseGroup::Triplet)) {
    return "pulse group 3 is not defined";
  }
  return "";
}

ChannelPulse takePulse(BitReader& r, bool withMode) {
  ChannelPulse p;
  if (withMode) {
    p.group = static_cast<PulseGroup>(r.take(2));
    r.take(3);  // X
  }
  p.pulse_width_us = static_cast<int>(r.take(9));
  p.current_mA = static_cast<int>(r.take(7));
  return p;
}

DecodedCommand decodeInit(BitReader& r, unsigned check) {
  DecodedCommand d;
  d.command = Command::Init;
  d.init.n_factor = static_cast<int>(r.take(3));
  d.init.channel_stim = static_cast<std::uint8_t>(r.take(8));
  d.init.channel_lf = static_cast<std::uint8_t>(r.take(8));
  r.take(2);  // X: no meaning, outside the checksum (SCIENCEMODE.md 5.3)
  d.init.group_time = static_cast<int>(r.take(5));
  d.init.main_time = static_cast<int>(r.take(11));
  const unsigned sum = static_cast<unsigned>(d.init.n_factor + d.init.channel_stim + d.init.channel_lf +
                                             d.init.group_time + d.init.main_time);
  if (check != sum % 8) {
    d.problem = "checksum wrong";
  } else if (!encodeInit(d.init).ok()) {
    // The encoder's constraints are the protocol's (SCIENCEMODE.md 5.3): one rule set for both sides.
    d.problem = "channel list outside the protocol's constraints";
  }
  return d;
}

DecodedCommand decodeUpdate(BitReader& r, unsigned check, int listChannels) {
  DecodedCommand d;
  d.command = Command::Update;
  d.pulse_count = static_cast<std::size_t>(std::clamp(listChannels, 1, kDeviceChannels));
  unsigned sum = 0;
  for (std::size_t i = 0; i < d.pulse_count; ++i) {
    d.pulses[i] = takePulse(r, true);
    sum += static_cast<unsigned>(d.pulses[i].group) + d.pulses[i].pulse_width_us + d.pulses[i].current_mA;
    if (*d.problem == '\0') {
      d.problem = fieldProblem(d.pulses[i]);
    }
  }
  if (check != sum % 32) {
    d.problem = "checksum wrong";
  }
  return d;
}

DecodedCommand decodeSinglePulse(BitReader& r, unsigned check) {
  DecodedCommand d;
  d.command = Command::SinglePulse;
  const unsigned number = r.take(3);
  r.take(2);  // X
  d.channel = static_cast<int>(number) + 1;
  d.pulses[0] = takePulse(r, false);
  d.pulse_count = 1;
  d.problem = fieldProblem(d.pulses[0]);
  if (check != (number + d.pulses[0].pulse_width_us + d.pulses[0].current_mA) % 32) {
    d.problem = "checksum wrong";
  }
  return d;
}

}  // namespace

std::size_t commandSize(std::uint8_t first, int listChannels) {
  switch (identOf(first)) {
    case Command::Init:
      return 6;
    case Command::Update:
      return 1 + 3 * static_cast<std::size_t>(std::clamp(listChannels, 1, kDeviceChannels));
    case Command::Stop:
      return 1;
    case Command::SinglePulse:
      return 4;
  }
  return 1;
}

DecodedCommand decodeCommand(std::span<const std::uint8_t> bytes, int listChannels) {
  DecodedCommand d;
  if (bytes.empty() || !(bytes[0] & 0x80)) {
    d.problem = "no start byte";
    return d;
  }
  d.command = identOf(bytes[0]);
  if (bytes.size() != commandSize(bytes[0], listChannels) ||
      std::any_of(bytes.begin() + 1, bytes.end(), [](std::uint8_t b) { return (b & 0x80) != 0; })) {
    d.problem = "wrong length";
    return d;
  }
  BitReader r(bytes);
  r.take(2);  // ident (the start bit 7 carries no field)
  const unsigned check = r.take(d.command == Command::Init ? 3 : 5);
  switch (d.command) {
    case Command::Init:
      d = decodeInit(r, check);
      break;
    case Command::Update:
      d = decodeUpdate(r, check, listChannels);
      break;
    case Command::Stop:
      d.problem = check == 0 ? "" : "checksum wrong";
      break;
    case Command::SinglePulse:
      d = decodeSinglePulse(r, check);
      break;
  }
  d.valid = *d.problem == '\0';
  return d;
}

void Sm1Device::receive(std::span<const std::uint8_t> bytes, const Handler& onCommand) {
  for (const std::uint8_t b : bytes) {
    if (b & 0x80) {
      if (pendingSize_ > 0) {
        complete(true, onCommand);  // a new start byte: the command before it was cut short
      }
      pending_[0] = b;
      pendingSize_ = 1;
    } else if (pendingSize_ == 0) {
      ++counters_.stray_bytes;
      continue;
    } else {
      pending_[pendingSize_++] = b;
    }
    const int channels = running() ? listChannels_ : lastListChannels_;
    if (pendingSize_ == commandSize(pending_[0], channels)) {
      complete(false, onCommand);
    }
  }
}

void Sm1Device::complete(bool truncated, const Handler& onCommand) {
  Received received;
  received.bytes = {pending_.data(), pendingSize_};
  received.truncated = truncated;
  if (truncated) {
    received.decoded.command = identOf(pending_[0]);
    received.decoded.problem = "cut short by the next command";
    ++counters_.truncated;
  } else {
    received.decoded = decodeCommand(received.bytes, running() ? listChannels_ : lastListChannels_);
    received.accepted = apply(received.decoded);
  }
  ++counters_.commands;
  if (!received.accepted) {
    ++counters_.refused;
  }
  // Table 12: bits 7..6 the ident of the command, bit 0 set when accepted (SCIENCEMODE.md 5.5).
  received.ack = static_cast<std::uint8_t>((static_cast<unsigned>(received.decoded.command) << 6) |
                                           (received.accepted ? 1U : 0U));
  pendingSize_ = 0;
  if (onCommand) {
    onCommand(received);
  }
}

bool Sm1Device::apply(const DecodedCommand& decoded) {
  if (!decoded.valid) {
    return false;
  }
  switch (decoded.command) {
    case Command::Init:
      list_ = decoded.init;
      listChannels_ = std::popcount(static_cast<unsigned>(list_.channel_stim));
      lastListChannels_ = listChannels_;
      output_ = {};
      return true;
    case Command::Update: {
      if (!running()) {
        ++counters_.updates_while_stopped;
        return false;  // refused until the next initialisation (SCIENCEMODE.md 5.4)
      }
      // The update carries no channel numbers: its entries follow the list's channels in order.
      std::size_t entry = 0;
      for (int channel = 0; channel < kDeviceChannels; ++channel) {
        if (list_.channel_stim & (1U << channel)) {
          output_[static_cast<std::size_t>(channel)] = decoded.pulses[entry++];
        }
      }
      return true;
    }
    case Command::Stop:
      listChannels_ = 0;
      output_ = {};
      return true;
    case Command::SinglePulse:
      return true;  // one pulse now; nothing that lasts
  }
  return false;
}

double Sm1Device::period_s() const {
  return running() ? (list_.main_time * 0.5 + 1.0) / 1000.0 : 0.0;
}

double chargeOf(const ChannelPulse& pulse) {
  return stimulation::pulseToCharge(
      {static_cast<double>(pulse.pulse_width_us), static_cast<double>(pulse.current_mA)});
}

}  // namespace reachstim::sciencemode1
