#include "devices/sciencemode2/sm2_protocol.h"

#include "devices/sciencemode/byte_stuffing.h"

#include <algorithm>
#include <string>

#include <cmath>

namespace reachstim::sciencemode2 {

namespace {

using sciencemode::appendForcedStuffed;
using sciencemode::appendStuffed;
using sciencemode::kStartByte;
using sciencemode::kStopByte;
using sciencemode::kStuffingByte;
using sciencemode::kStuffingKey;

// The longest frame: start, 2 + 2 header bytes, packet number, command and kMaxData data, all stuffed,
// stop.
constexpr std::size_t kMaxFrameBytes = 1 + 4 + 2 * (2 + kMaxData) + 1;

Bytes frameOrDie(std::uint8_t number, Command command, std::span<const std::uint8_t> data) {
  return encodeFrame(number, static_cast<std::uint8_t>(command), data).value();  // data is short
}

void putPulse(Bytes& data, const ChannelPulse& pulse) {
  data.push_back(static_cast<std::uint8_t>(pulse.mode));
  data.push_back(static_cast<std::uint8_t>(pulse.pulse_width_us >> 8));  // MSB first (SCIENCEMODE.md 6.2)
  data.push_back(static_cast<std::uint8_t>(pulse.pulse_width_us & 0xFF));
  data.push_back(static_cast<std::uint8_t>(pulse.current_mA));
}

}  // namespace

std::uint8_t crc8(std::span<const std::uint8_t> bytes) {
  std::uint8_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x07 : crc << 1);
    }
  }
  return crc;
}

Result<Bytes> encodeFrame(std::uint8_t number, std::uint8_t command, std::span<const std::uint8_t> data) {
  if (data.size() > kMaxData) {
    return Error{"ScienceMode 2: " + std::to_string(data.size()) + " data bytes (at most 60)"};
  }
  Bytes content;
  content.reserve(2 * (2 + data.size()));
  appendStuffed(content, number);
  appendStuffed(content, command);
  for (std::uint8_t b : data) {
    appendStuffed(content, b);
  }
  Bytes frame;
  frame.reserve(content.size() + 6);
  frame.push_back(kStartByte);
  appendForcedStuffed(frame, crc8(content));
  appendForcedStuffed(frame, static_cast<std::uint8_t>(content.size()));
  frame.insert(frame.end(), content.begin(), content.end());
  frame.push_back(kStopByte);
  return frame;
}

ChannelListInit reachstimChannelList() {
  ChannelListInit init;
  init.active = 0x0F;          // channels 1..4: channelOf(Muscle) for the four muscles
  init.inter_pulse_code = 13;  // 13 * 0.5 + 1.5 = 8 ms
  init.main_code = 78;         // 78 * 0.5 + 1 = 40 ms
  return init;
}

Bytes encodeInitAck(std::uint8_t number, std::int8_t result) {
  const std::uint8_t data[] = {static_cast<std::uint8_t>(result)};
  return frameOrDie(number, Command::InitAck, data);
}

Bytes encodeWatchdog(std::uint8_t number) {
  return frameOrDie(number, Command::Watchdog, {});
}

Bytes encodeGetStimulationMode(std::uint8_t number) {
  return frameOrDie(number, Command::GetStimulationMode, {});
}

Result<Bytes> encodeInitChannelListMode(std::uint8_t number, const ChannelListInit& init) {
  const std::string what = "ScienceMode 2 channel list initialisation: ";
  if (init.active == 0) {
    return Error{what + "no channel selected"};
  }
  if ((init.low_frequency & ~init.active) != 0) {
    return Error{what + "a low-frequency channel is not in the channel list"};
  }
  if (init.low_frequency_factor < 0 || init.low_frequency_factor > 7) {
    return Error{what + "low-frequency factor " + std::to_string(init.low_frequency_factor) +
                 " is outside 0..7"};
  }
  if (init.inter_pulse_code < 0 || init.inter_pulse_code > 255) {
    return Error{what + "inter-pulse code " + std::to_string(init.inter_pulse_code) + " is outside 0..255"};
  }
  if (init.main_code < 0 || init.main_code > 2048) {
    return Error{what + "main interval code " + std::to_string(init.main_code) + " is outside 0..2048"};
  }
  if (init.execution != 0 && init.execution != 1) {
    return Error{what + "channel execution must be 0 or 1"};
  }
  const std::uint8_t data[] = {static_cast<std::uint8_t>(init.low_frequency_factor),
                               init.active,
                               init.low_frequency,
                               static_cast<std::uint8_t>(init.inter_pulse_code),
                               static_cast<std::uint8_t>(init.main_code >> 8),
                               static_cast<std::uint8_t>(init.main_code & 0xFF),
                               static_cast<std::uint8_t>(init.execution)};
  return frameOrDie(number, Command::InitChannelListMode, data);
}

const char* pulseProblem(const ChannelPulse& pulse) {
  if (pulse.pulse_width_us != 0 &&
      (pulse.pulse_width_us < kPulseWidthMin_us || pulse.pulse_width_us > kPulseWidthMax_us)) {
    return "pulse width must be 0 or 20..500 us (the firmware raises shorter pulses to 20 us)";
  }
  if (pulse.current_mA < 0 || pulse.current_mA > kCurrentMax_mA) {
    return "current must be within 0..130 mA";
  }
  if (pulse.mode != PulseMode::Single && pulse.mode != PulseMode::Doublet &&
      pulse.mode != PulseMode::Triplet) {
    return "pulse mode must be single, doublet or triplet";
  }
  return "";
}

Result<Bytes> encodeStartChannelListMode(std::uint8_t number, std::span<const ChannelPulse> pulses) {
  if (pulses.empty() || pulses.size() > kDeviceChannels) {
    return Error{"ScienceMode 2 update: " + std::to_string(pulses.size()) + " channels (the list has 1..8)"};
  }
  Bytes data;
  data.reserve(4 * pulses.size());
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    const char* problem = pulseProblem(pulses[i]);
    if (*problem != '\0') {
      return Error{"ScienceMode 2 update, list entry " + std::to_string(i + 1) + ": " + problem + " (got " +
                   std::to_string(pulses[i].pulse_width_us) + " us, " + std::to_string(pulses[i].current_mA) +
                   " mA)"};
    }
    putPulse(data, pulses[i]);
  }
  return frameOrDie(number, Command::StartChannelListMode, data);
}

Bytes encodeStopChannelListMode(std::uint8_t number) {
  return frameOrDie(number, Command::StopChannelListMode, {});
}

Result<Bytes> encodeSinglePulse(std::uint8_t number, int channel, const ChannelPulse& pulse) {
  if (channel < 1 || channel > kDeviceChannels) {
    return Error{"ScienceMode 2 single pulse: channel " + std::to_string(channel) + " is outside 1..8"};
  }
  const char* problem = pulseProblem(pulse);
  if (*problem != '\0') {
    return Error{std::string("ScienceMode 2 single pulse: ") + problem};
  }
  if (pulse.mode != PulseMode::Single) {
    return Error{"ScienceMode 2 single pulse: only single pulses"};
  }
  const std::uint8_t data[] = {
      static_cast<std::uint8_t>(channel - 1), static_cast<std::uint8_t>(pulse.pulse_width_us >> 8),
      static_cast<std::uint8_t>(pulse.pulse_width_us & 0xFF), static_cast<std::uint8_t>(pulse.current_mA)};
  return frameOrDie(number, Command::SinglePulse, data);
}

void FrameFinder::feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out) {
  for (std::uint8_t b : bytes) {
    if (!inFrame_) {
      if (b == kStartByte) {
        inFrame_ = true;
        pending_.clear();
      } else {
        ++garbage_;
      }
      continue;
    }
    const std::size_t position = pending_.size();
    if (position == 1 || position == 3) {
      // The checksum's or the length's value byte: always behind a stuffing byte, so any value, even
      // a start or stop byte (a checksum of 0xA5 is sent as 81 F0; SCIENCEMODE.md 6.2).
      pending_.push_back(b);
    } else if (b == kStartByte) {
      // The frame so far never ended: restart at this start byte.
      (position == 0 ? garbage_ : bad_) += 1;
      pending_.clear();
    } else if ((position == 0 || position == 2) && b != kStuffingByte) {
      ++bad_;  // not a frame's header: wait for the next start byte
      inFrame_ = false;
    } else if (b == kStopByte) {
      if (!finish(out)) {
        resync(b, out);
      }
    } else if (position >= kMaxFrameBytes - 2) {
      ++bad_;  // too long to be a frame
      resync(b, out);
    } else {
      pending_.push_back(b);
    }
  }
}

void FrameFinder::resync(std::uint8_t last, std::vector<Frame>& out) {
  inFrame_ = false;
  // A start byte taken as a header value may have been a torn frame's successor: search again from
  // there, so that a frame cut after its header's stuffing byte does not cost the next one too.
  const auto start = std::find(pending_.begin(), pending_.end(), kStartByte);
  if (start == pending_.end()) {
    return;
  }
  Bytes rest(start, pending_.end());
  rest.push_back(last);
  pending_.clear();
  feed(rest, out);
}

bool FrameFinder::finish(std::vector<Frame>& out) {
  inFrame_ = false;
  // checksum and length, each as stuffing byte + value ^ key, then at least packet number and command.
  if (pending_.size() < 6 || pending_[0] != kStuffingByte || pending_[2] != kStuffingByte) {
    ++bad_;
    return false;
  }
  const auto checksum = static_cast<std::uint8_t>(pending_[1] ^ kStuffingKey);
  const auto length = static_cast<std::size_t>(pending_[3] ^ kStuffingKey);
  const std::span<const std::uint8_t> content(pending_.data() + 4, pending_.size() - 4);
  if (content.size() != length || crc8(content) != checksum) {
    ++bad_;
    return false;
  }
  auto plain = sciencemode::unstuff(content);
  // More data than a packet may carry (SCIENCEMODE.md 6.2) is no packet of the device's: the stuffed
  // size alone lets up to twice as many plain bytes through (found by fuzz/fuzz_sm2_frames).
  if (!plain || plain->size() < 2 || plain->size() - 2 > kMaxData) {
    ++bad_;
    return false;
  }
  Frame frame;
  frame.number = (*plain)[0];
  frame.command = (*plain)[1];
  frame.data.assign(plain->begin() + 2, plain->end());
  out.push_back(std::move(frame));
  return true;
}

const char* resultText(int result) {
  switch (result) {
    case 0:
      return "ok";
    case -1:
      return "transfer error";
    case -2:
      return "parameter error";
    case -3:
      return "wrong mode";
    case kResultIncompatible:
      return "incompatible protocol version";
    case -8:
      return "busy";
    default:
      return "error";
  }
}

const char* stimulationErrorText(int code) {
  switch (code) {
    case static_cast<int>(StimulationFault::EmergencySwitch):
      return "emergency switch pressed or not connected — stimulation stopped";
    case static_cast<int>(StimulationFault::Electrode):
      return "electrode error on a channel — check the electrodes";
    case static_cast<int>(StimulationFault::Module):
      return "stimulation module error — the device stopped stimulating; switch it off and on";
    default:
      return "stimulation error — the device stopped stimulating";
  }
}

Result<DevicePacket> decodeDevicePacket(const Frame& frame) {
  DevicePacket packet;
  packet.number = frame.number;
  packet.command = static_cast<Command>(frame.command);
  const auto need = [&](std::size_t n) -> Result<DevicePacket> {
    return Error{"ScienceMode 2 packet " + std::to_string(frame.command) + ": " +
                 std::to_string(frame.data.size()) + " data bytes, needs " + std::to_string(n)};
  };
  const auto signedByte = [](std::uint8_t b) { return static_cast<int>(static_cast<std::int8_t>(b)); };
  switch (packet.command) {
    case Command::Init:
      if (frame.data.empty()) {
        return need(1);
      }
      packet.kind = DevicePacket::Kind::Init;
      packet.version = frame.data[0];
      return packet;
    case Command::UnknownCommand:
      packet.kind = DevicePacket::Kind::UnknownCommand;
      return packet;
    case Command::StimulationError:
      if (frame.data.empty()) {
        return need(1);
      }
      packet.kind = DevicePacket::Kind::StimulationError;
      packet.result = signedByte(frame.data[0]);
      return packet;
    case Command::GetStimulationModeAck:
    case Command::InitChannelListModeAck:
    case Command::StartChannelListModeAck:
    case Command::StopChannelListModeAck:
    case Command::SinglePulseAck:
      if (frame.data.empty()) {
        return need(1);
      }
      packet.kind = DevicePacket::Kind::Ack;
      packet.acknowledges = static_cast<Command>(frame.command - 1);
      packet.result = signedByte(frame.data[0]);
      return packet;
    default:
      packet.kind = DevicePacket::Kind::Other;
      return packet;
  }
}

Result<ChannelPulse> pulseForCharge(double charge_uC, double max_charge_uC) {
  auto split = stimulation::devicePulseForCharge(charge_uC, max_charge_uC, kChargeSteps);
  if (!split) {
    return Error{split.error()};
  }
  ChannelPulse pulse;
  // Whole device steps already (devicePulseForCharge floors to them).
  pulse.pulse_width_us = static_cast<int>(std::lround(split->pulse_width_us));
  pulse.current_mA = static_cast<int>(std::lround(split->current_mA));
  return pulse;
}

}  // namespace reachstim::sciencemode2
