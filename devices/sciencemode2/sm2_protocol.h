#pragma once
// ScienceMode 2 (HASOMED RehaStim 2), the bytes on the wire: the frame (start and stop byte, byte
// stuffing, CRC-8, length, packet number), the host's commands (InitAck, Watchdog, the channel list mode
// and the single pulse) and the device's packets (Init, the acknowledgements with their result, the
// unsolicited StimulationError). Pure C++, no Qt, no I/O. Layout, codes and ranges:
// docs/SCIENCEMODE.md section 6.
//
// Every encoder validates its input first and refuses anything the device would not accept (or would
// change, such as a pulse under the firmware's 20 us) with a Result error; nothing is clamped.
//
// Threads: every function is pure, any thread; FrameFinder is one object per reader. They allocate.

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/stimulation/device_pulse.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace reachstim::sciencemode2 {

using Bytes = std::vector<std::uint8_t>;

// Command ids (SCIENCEMODE.md 6.3). An acknowledgement's id is its command's plus one.
enum class Command : std::uint8_t {
  Init = 1,  // device -> host, repeated every 500 ms until answered
  InitAck = 2,
  UnknownCommand = 3,  // device -> host: it did not know the command with that packet number
  Watchdog = 4,
  GetStimulationMode = 10,
  GetStimulationModeAck = 11,
  InitChannelListMode = 30,
  InitChannelListModeAck = 31,
  StartChannelListMode = 32,  // starts the list, and updates it while it runs
  StartChannelListModeAck = 33,
  StopChannelListMode = 34,
  StopChannelListModeAck = 35,
  SinglePulse = 36,
  SinglePulseAck = 37,
  StimulationError = 38,  // device -> host, unsolicited
};

// Protocol ranges (SCIENCEMODE.md 6.4). The firmware raises pulses shorter than 20 us to 20 us, so the
// encoder refuses 1..19 us rather than let the device deliver more than was asked.
inline constexpr int kPulseWidthMin_us = 20;
inline constexpr int kPulseWidthMax_us = 500;
inline constexpr int kCurrentMax_mA = 130;
inline constexpr int kDeviceChannels = 8;
inline constexpr std::size_t kMaxData = 60;  // data bytes of one packet (the document: fewer than 61)
inline constexpr std::uint8_t kInitProtocolVersion = 1;

// What ReachStim sends for a charge: HASOMED's device table gives 2 mA steps up to 126 mA (the protocol
// field holds 0..130), so charges are rounded down to those (SCIENCEMODE.md 6.4).
inline constexpr stimulation::DeviceSteps kChargeSteps{kPulseWidthMin_us, 1.0, 2.0, 126.0};

// Muscle m is channel index(m) + 1 (biceps 1, anterior 2, posterior 3, medial deltoid 4), as on SM1.
constexpr int channelOf(Muscle m) {
  return static_cast<int>(index(m)) + 1;
}

enum class PulseMode : std::uint8_t { Single = 0, Doublet = 1, Triplet = 2 };

struct ChannelPulse {
  int pulse_width_us = 0;  // 0 or 20..500
  int current_mA = 0;      // 0..130
  PulseMode mode = PulseMode::Single;
};

// InitChannelListMode in the protocol's codes: t2 (inter-pulse interval of doublets and triplets) =
// inter_pulse_code * 0.5 ms + 1.5 ms, t1 (main interval) = main_code * 0.5 ms + 1 ms, main_code 0 = one
// shot.
struct ChannelListInit {
  int low_frequency_factor = 0;    // 0..7
  std::uint8_t active = 0;         // bit 0 = channel 1
  std::uint8_t low_frequency = 0;  // a subset of active
  int inter_pulse_code = 0;        // 0..255
  int main_code = 0;               // 0..2048
  int execution = 0;               // 0 = a fixed 1.5 ms slot per channel, 1 = as fast as possible
};

// Channels 1..4, none low-frequency, t1 = 40 ms (25 Hz, paper 2.3), t2 = 8 ms (the firmware's minimum;
// ReachStim sends single pulses, so t2 is unused), fixed slots.
ChannelListInit reachstimChannelList();

// A whole frame on the wire: F0, checksum and length (each always stuffed), the stuffed packet number,
// command and data, 0F. The CRC-8 (polynomial 0x07, initial 0, no reflection) and the length cover the
// stuffed packet number, command and data. Refused: more than kMaxData data bytes.
Result<Bytes> encodeFrame(std::uint8_t number, std::uint8_t command, std::span<const std::uint8_t> data);
std::uint8_t crc8(std::span<const std::uint8_t> bytes);

// The host's commands. `number` is the host's packet number, except for InitAck, which repeats the
// number of the device's Init.
Bytes encodeInitAck(std::uint8_t number, std::int8_t result);
Bytes encodeWatchdog(std::uint8_t number);
Bytes encodeGetStimulationMode(std::uint8_t number);
Result<Bytes> encodeInitChannelListMode(std::uint8_t number, const ChannelListInit& init);
// One pulse per active channel, in increasing channel number (the list's order).
Result<Bytes> encodeStartChannelListMode(std::uint8_t number, std::span<const ChannelPulse> pulses);
Bytes encodeStopChannelListMode(std::uint8_t number);
// channel 1..8.
Result<Bytes> encodeSinglePulse(std::uint8_t number, int channel, const ChannelPulse& pulse);

// Problems with a pulse against the protocol ranges; "" when it is valid. Static text.
const char* pulseProblem(const ChannelPulse& pulse);

// One frame as received: checksum, length and stuffing were right.
struct Frame {
  std::uint8_t number = 0;
  std::uint8_t command = 0;
  Bytes data;
};

// Finds frames in a byte stream fed in arbitrary pieces: bytes outside a frame are garbage; a second
// start byte before a stop byte restarts the frame there, except as the value byte of the checksum or
// the length, which may be any byte; a frame whose checksum, length or stuffing is wrong, or that grows
// beyond the longest possible frame, is dropped and counted.
class FrameFinder {
 public:
  // Appends the frames completed by `bytes` to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out);
  std::uint64_t garbageBytes() const { return garbage_; }
  std::uint64_t badFrames() const { return bad_; }

 private:
  bool finish(std::vector<Frame>& out);  // false: the frame was bad
  void resync(std::uint8_t last, std::vector<Frame>& out);
  Bytes pending_;  // bytes after the start byte
  bool inFrame_ = false;
  std::uint64_t garbage_ = 0;
  std::uint64_t bad_ = 0;
};

// Acknowledgement results (SCIENCEMODE.md 6.3).
inline constexpr int kResultOk = 0;
inline constexpr int kResultIncompatible = -5;  // InitAck: the host does not speak the device's version
const char* resultText(int result);

// StimulationError codes and what the therapist is told.
enum class StimulationFault : std::int8_t { EmergencySwitch = -1, Electrode = -2, Module = -3 };
const char* stimulationErrorText(int code);

// What a device packet means to the host.
struct DevicePacket {
  enum class Kind { Init, Ack, UnknownCommand, StimulationError, Other };
  Kind kind = Kind::Other;
  std::uint8_t number = 0;
  Command command = Command::Init;       // the packet's own id
  Command acknowledges = Command::Init;  // Ack: the command it answers
  int result = 0;                        // Ack: the signed result; StimulationError: the code
  int version = 0;                       // Init: the protocol version
};
// Refused: data too short for the packet's id. An Init of another protocol version is still an Init
// (the host answers it with kResultIncompatible).
Result<DevicePacket> decodeDevicePacket(const Frame& frame);

// The device pulse for a charge (uC): the paper 2.3 split rounded down to kChargeSteps
// (engine/stimulation/device_pulse.h), with its refusals.
Result<ChannelPulse> pulseForCharge(double charge_uC, double max_charge_uC);

}  // namespace reachstim::sciencemode2
