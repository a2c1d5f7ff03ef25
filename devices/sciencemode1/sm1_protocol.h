#pragma once
// ScienceMode 1 (HASOMED RehaStim 1), the bytes on the wire: channel list mode initialisation, update
// and stop, the single pulse, and the one-byte acknowledgement. Pure C++, no Qt, no I/O. Field layout,
// checksums and ranges: docs/SCIENCEMODE.md section 5.
//
// Framing (SCIENCEMODE.md 5.2): the first byte of a command has bit 7 set, every other byte has it
// clear; the fields are packed MSB-first over the 7 free bits of each byte; the checksum sits in byte 1.
//
// Every encoder validates its input first and refuses anything the device would not accept with a
// Result error; nothing out of range is ever clamped into a packet.
//
// Threads: every function is pure; any thread. The encoders and decodeAck() do not allocate unless
// they return an error.

#include "engine/common/arm.h"
#include "engine/common/result.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace reachstim::sciencemode1 {

// The command ident of byte 1 (bits 6..5) and of the acknowledgement (bits 7..6).
enum class Command : std::uint8_t { Init = 0, Update = 1, Stop = 2, SinglePulse = 3 };

// Device ranges (SCIENCEMODE.md 5.1): pulse width 0 or 20..500 us in 1 us steps, current 0..126 mA in
// 2 mA steps. The protocol fields would hold more (10 us, 127 mA); the device table is the stricter.
inline constexpr int kPulseWidthMin_us = 20;
inline constexpr int kPulseWidthMax_us = 500;
inline constexpr int kCurrentMax_mA = 126;
inline constexpr int kCurrentStep_mA = 2;
inline constexpr int kDeviceChannels = 8;  // module A = channels 1..4, module B = 5..8

// ReachStim's channel mapping: Muscle m (engine/common/arm.h order) is RehaStim channel index(m) + 1,
// so biceps = 1, anterior deltoid = 2, posterior deltoid = 3, medial deltoid = 4, all on module A.
constexpr int channelOf(Muscle m) {
  return static_cast<int>(index(m)) + 1;
}

// Pulses per period of a channel: single, doublet, triplet (update field Mode).
enum class PulseGroup : std::uint8_t { Single = 0, Doublet = 1, Triplet = 2 };

struct ChannelPulse {
  int pulse_width_us = 0;  // 0 or kPulseWidthMin_us..kPulseWidthMax_us
  int current_mA = 0;      // 0..kCurrentMax_mA, even
  PulseGroup group = PulseGroup::Single;
};

// The channel list mode initialisation (SCIENCEMODE.md 5.3). Times are in the protocol's codes:
// t1 = main_time * 0.5 ms + 1 ms, t2 = group_time * 0.5 ms + 1.5 ms.
struct ChannelListInit {
  std::uint8_t channel_stim = 0;  // bit 0 = channel 1 ... bit 7 = channel 8
  std::uint8_t channel_lf = 0;    // low-frequency channels, a subset of channel_stim
  int n_factor = 0;               // 0..7: periods skipped by the low-frequency channels
  int group_time = 0;             // t2 code
  int main_time = 0;              // t1 code
};

// ReachStim's list: channels 1..4, no low-frequency channel, t1 = 40 ms (25 Hz, paper 2.3), t2 = 6 ms
// (the smallest t2 for four channels on one module, 4 x 1.5 ms).
ChannelListInit reachstimChannelList();

// A command as sent: at most one byte plus three per channel.
struct Packet {
  std::array<std::uint8_t, 1 + 3 * kDeviceChannels> bytes{};
  std::size_t size = 0;
  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

// Problems with a pulse against the device ranges; "" when it is valid. Static text, never allocates.
const char* pulseProblem(const ChannelPulse& pulse);

Result<Packet> encodeInit(const ChannelListInit& init);
// One pulse per channel of the list, in increasing channel number (the update carries no channel
// numbers: the order is that of the initialised list).
Result<Packet> encodeUpdate(std::span<const ChannelPulse> pulses);
Packet encodeStop();
// channel 1..8.
Result<Packet> encodeSinglePulse(int channel, const ChannelPulse& pulse);

// What an acknowledgement byte says about the command it should acknowledge.
enum class Ack { Positive, Negative, Unknown };
// Positive/Negative only for the exact bytes of `command` (ident in bits 7..6, bits 5..1 zero, bit 0 =
// OK); anything else, including another command's acknowledgement, is Unknown.
Ack decodeAck(std::uint8_t byte, Command command);

// The device pulse for a charge (uC) by the paper 2.3 equal split (engine/stimulation/device_pulse.h),
// rounded DOWN to the device steps, so the device never delivers more than commanded. A charge too small for
// the shortest pulse (pulse width under 20 us or current under 2 mA, i.e. under about 0.1 uC) is sent as no
// pulse. Refused: NaN charge or limit, a negative charge, a charge above `max_charge_uC` (the calibrated
// maximum) or above the device's 63.5 uC.
Result<ChannelPulse> pulseForCharge(double charge_uC, double max_charge_uC);

}  // namespace reachstim::sciencemode1
