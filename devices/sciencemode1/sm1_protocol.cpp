#include "devices/sciencemode1/sm1_protocol.h"

#include "engine/stimulation/device_pulse.h"

#include <bit>
#include <string>

namespace reachstim::sciencemode1 {

namespace {

// Appends fields MSB-first to a stream of 7-bit groups; byte 1 gets the start bit 7.
class BitPacker {
 public:
  void put(unsigned value, int bits) {
    for (int i = bits - 1; i >= 0; --i) {
      const std::size_t byte = bit_ / 7;
      const int pos = 6 - static_cast<int>(bit_ % 7);
      if ((value >> i) & 1U) {
        packet_.bytes[byte] |= static_cast<std::uint8_t>(1U << pos);
      }
      ++bit_;
    }
  }
  Packet finish() {
    packet_.size = (bit_ + 6) / 7;
    packet_.bytes[0] |= 0x80;
    return packet_;
  }

 private:
  Packet packet_;
  std::size_t bit_ = 0;
};

constexpr double kMsPerCode = 0.5;
constexpr double kMainTimeOffset_ms = 1.0;   // t1 = main_time * 0.5 ms + 1 ms
constexpr double kGroupTimeOffset_ms = 1.5;  // t2 = group_time * 0.5 ms + 1.5 ms
constexpr double kSlot_ms = 1.5;             // each channel of a module takes 1.5 ms

double mainTime_ms(int code) {
  return code * kMsPerCode + kMainTimeOffset_ms;
}
double groupTime_ms(int code) {
  return code * kMsPerCode + kGroupTimeOffset_ms;
}

std::string toText(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') {
    s.pop_back();
  }
  return s;
}

}  // namespace

ChannelListInit reachstimChannelList() {
  ChannelListInit init;
  init.channel_stim = 0x0F;  // channels 1..4: channelOf(Muscle) for the four muscles
  init.channel_lf = 0;
  init.n_factor = 0;
  init.group_time = 9;  // 9 * 0.5 + 1.5 = 6 ms
  init.main_time = 78;  // 78 * 0.5 + 1 = 40 ms
  return init;
}

const char* pulseProblem(const ChannelPulse& pulse) {
  if (pulse.pulse_width_us != 0 &&
      (pulse.pulse_width_us < kPulseWidthMin_us || pulse.pulse_width_us > kPulseWidthMax_us)) {
    return "pulse width must be 0 or 20..500 us";
  }
  if (pulse.current_mA < 0 || pulse.current_mA > kCurrentMax_mA) {
    return "current must be within 0..126 mA";
  }
  if (pulse.current_mA % kCurrentStep_mA != 0) {
    return "current must be a multiple of 2 mA";
  }
  if (pulse.group != PulseGroup::Single && pulse.group != PulseGroup::Doublet &&
      pulse.group != PulseGroup::Triplet) {
    return "pulse group must be single, doublet or triplet";
  }
  return "";
}

Result<Packet> encodeInit(const ChannelListInit& init) {
  if (init.channel_stim == 0) {
    return Error{"ScienceMode 1 init: no channel selected"};
  }
  if ((init.channel_lf & ~init.channel_stim) != 0) {
    return Error{"ScienceMode 1 init: a low-frequency channel is not in the channel list"};
  }
  if (init.n_factor < 0 || init.n_factor > 7) {
    return Error{"ScienceMode 1 init: N_Factor " + std::to_string(init.n_factor) + " is outside 0..7"};
  }
  // t2 within 3..16 ms and t1 within 3..1023.5 ms (SCIENCEMODE.md 5.3).
  if (init.group_time < 3 || init.group_time > 29) {
    return Error{"ScienceMode 1 init: group time " + toText(groupTime_ms(init.group_time)) +
                 " ms is outside 3..16 ms"};
  }
  if (init.main_time < 4 || init.main_time > 2045) {
    return Error{"ScienceMode 1 init: main time " + toText(mainTime_ms(init.main_time)) +
                 " ms is outside 3..1023.5 ms"};
  }
  const int moduleA = std::popcount(static_cast<unsigned>(init.channel_stim & 0x0F));
  const int moduleB = std::popcount(static_cast<unsigned>(init.channel_stim & 0xF0));
  const double minGroup_ms = kSlot_ms * std::max(moduleA, moduleB);
  if (groupTime_ms(init.group_time) < minGroup_ms) {
    return Error{"ScienceMode 1 init: group time " + toText(groupTime_ms(init.group_time)) +
                 " ms is shorter than 1.5 ms per channel of a module (" + toText(minGroup_ms) + " ms)"};
  }
  if (mainTime_ms(init.main_time) < groupTime_ms(init.group_time) + kSlot_ms) {
    return Error{"ScienceMode 1 init: main time " + toText(mainTime_ms(init.main_time)) +
                 " ms is shorter than the group time plus 1.5 ms"};
  }
  const unsigned check =
      (init.n_factor + init.channel_stim + init.channel_lf + init.group_time + init.main_time) % 8;
  BitPacker p;
  p.put(static_cast<unsigned>(Command::Init), 2);
  p.put(check, 3);
  p.put(init.n_factor, 3);
  p.put(init.channel_stim, 8);
  p.put(init.channel_lf, 8);
  p.put(0, 2);  // X: no meaning, kept 0 and outside the checksum (SCIENCEMODE.md 5.3)
  p.put(init.group_time, 5);
  p.put(init.main_time, 11);
  return p.finish();
}

Result<Packet> encodeUpdate(std::span<const ChannelPulse> pulses) {
  if (pulses.empty() || pulses.size() > kDeviceChannels) {
    return Error{"ScienceMode 1 update: " + std::to_string(pulses.size()) + " channels (the list has 1..8)"};
  }
  unsigned sum = 0;
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    const char* problem = pulseProblem(pulses[i]);
    if (*problem != '\0') {
      return Error{"ScienceMode 1 update, list entry " + std::to_string(i + 1) + ": " + problem + " (got " +
                   std::to_string(pulses[i].pulse_width_us) + " us, " + std::to_string(pulses[i].current_mA) +
                   " mA)"};
    }
    sum += static_cast<unsigned>(pulses[i].group) + pulses[i].pulse_width_us + pulses[i].current_mA;
  }
  BitPacker p;
  p.put(static_cast<unsigned>(Command::Update), 2);
  p.put(sum % 32, 5);
  for (const ChannelPulse& pulse : pulses) {
    p.put(static_cast<unsigned>(pulse.group), 2);
    p.put(0, 3);  // X
    p.put(pulse.pulse_width_us, 9);
    p.put(pulse.current_mA, 7);
  }
  return p.finish();
}

Packet encodeStop() {
  BitPacker p;
  p.put(static_cast<unsigned>(Command::Stop), 2);
  p.put(0, 5);  // the checksum of no fields
  return p.finish();
}

Result<Packet> encodeSinglePulse(int channel, const ChannelPulse& pulse) {
  if (channel < 1 || channel > kDeviceChannels) {
    return Error{"ScienceMode 1 single pulse: channel " + std::to_string(channel) + " is outside 1..8"};
  }
  const char* problem = pulseProblem(pulse);
  if (*problem != '\0') {
    return Error{std::string("ScienceMode 1 single pulse: ") + problem};
  }
  if (pulse.group != PulseGroup::Single) {
    return Error{"ScienceMode 1 single pulse: only single pulses"};
  }
  const unsigned number = channel - 1;
  BitPacker p;
  p.put(static_cast<unsigned>(Command::SinglePulse), 2);
  p.put((number + pulse.pulse_width_us + pulse.current_mA) % 32, 5);
  p.put(number, 3);
  p.put(0, 2);  // X
  p.put(pulse.pulse_width_us, 9);
  p.put(pulse.current_mA, 7);
  return p.finish();
}

Ack decodeAck(std::uint8_t byte, Command command) {
  const auto ident = static_cast<std::uint8_t>(static_cast<unsigned>(command) << 6);
  if (byte == (ident | 1U)) {
    return Ack::Positive;
  }
  if (byte == ident) {
    return Ack::Negative;
  }
  return Ack::Unknown;
}

Result<ChannelPulse> pulseForCharge(double charge_uC, double max_charge_uC) {
  constexpr stimulation::DeviceSteps kSteps{kPulseWidthMin_us, kPulseWidthMax_us, kCurrentStep_mA,
                                            kCurrentMax_mA};
  auto split = stimulation::devicePulseForCharge(charge_uC, max_charge_uC, kSteps);
  if (!split) {
    return Error{split.error()};
  }
  ChannelPulse pulse;
  pulse.pulse_width_us = split->pulse_width_us;
  pulse.current_mA = split->current_mA;
  return pulse;
}

}  // namespace reachstim::sciencemode1
