#pragma once
// ScienceMode 4 (HASOMED RehaMove 3, P24; ScienceMode 3 frames alike), the bytes on the wire: the frame
// (start byte, stuffed length and CRC, packet number and command, stuffed data, stop byte), the mid level
// commands ReachStim uses (Ml_init, Ml_update, Ml_stop, Ml_get_current_data), the low level ones the
// protocol document gives examples for (Ll_init, Ll_channel_config, Ll_stop: encoded and tested, not used
// by the backend), and the decoding of the acknowledgements. Pure C++, no Qt, no I/O. Layout, results
// and ranges: docs/SCIENCEMODE.md section 7.
//
// Every encoder validates first and refuses what the device would not accept with a Result error; nothing
// out of range is clamped into a frame.
//
// Threads: any; pure functions. Encoders and decoders allocate (frames are vectors): the backend calls
// them on its I/O thread, never on the tick.

#include "engine/common/arm.h"
#include "engine/common/result.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace reachstim::sciencemode4 {

using Bytes = std::vector<std::uint8_t>;

// Command numbers (10 bits); each command's acknowledgement is the next number.
enum class Command : std::uint16_t {
  LlInit = 0,
  LlInitAck = 1,
  LlChannelConfig = 2,
  LlChannelConfigAck = 3,
  LlStop = 4,
  LlStopAck = 5,
  MlInit = 30,
  MlInitAck = 31,
  MlUpdate = 32,
  MlUpdateAck = 33,
  MlStop = 34,
  MlStopAck = 35,
  MlGetCurrentData = 36,
  MlGetCurrentDataAck = 37,
  GeneralError = 66,    // the device could not read a command
  UnknownCommand = 67,  // the device does not know the command number
};
constexpr Command ackOf(Command c) {
  return static_cast<Command>(static_cast<std::uint16_t>(c) + 1);
}

inline constexpr int kPacketNumberModulo = 64;  // 6 bits, echoed in the acknowledgement
inline constexpr std::size_t kMinFrameSize = 12;
inline constexpr std::size_t kMaxFrameSize = 1200;
inline constexpr std::size_t kHeaderSize = 9;  // start byte, stuffed length (4 bytes), stuffed CRC (4)

// CRC-16/XMODEM (polynomial 0x1021, initial 0, not reflected, no final XOR): check("123456789") = 0x31C3.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

// A frame as sent: start byte, length and CRC (each byte sent as 0x81, byte ^ 0x55), then from index 9 on
// the stuffed packet number << 2 | command >> 8, command & 0xFF and data, then the stop byte. Length =
// the whole stuffed frame; CRC over its stuffed bytes from index 9 up to (not including) the stop byte.
// Refused: a packet number outside 0..63, a command above 1023, a frame longer than 1200 bytes.
Result<Bytes> encodeFrame(int packet_number, Command command, std::span<const std::uint8_t> data);

struct Frame {
  int packet_number = 0;
  Command command = Command::GeneralError;
  Bytes data;  // unstuffed, after the two command bytes
};
// One whole frame (start byte to stop byte). The error says what is wrong (length, CRC, stuffing, ...).
Result<Frame> decodeFrame(std::span<const std::uint8_t> wire);

// --- Mid level ------------------------------------------------------------------------------------------

// Device ranges (SCIENCEMODE.md 7.1). A point lasts 0..4095 us (12 bits); a phase of a pulse at least
// 20 us; the current is -130..130 mA in 0.5 mA steps (the field would hold +-150 mA).
inline constexpr int kPointDurationMax_us = 4095;
inline constexpr int kPhaseMin_us = 20;
inline constexpr double kCurrentMax_mA = 130.0;
inline constexpr double kCurrentStep_mA = 0.5;
inline constexpr int kMaxPoints = 16;
inline constexpr int kDeviceChannels = 8;  // the P24's; the RehaMove 3 has channels 1..4
inline constexpr int kReachstimChannels = 4;

// ReachStim's channel mapping, as for the RehaStim 1: Muscle m (engine/common/arm.h order) is channel
// index(m) + 1: biceps 1 (red), anterior deltoid 2 (blue), posterior deltoid 3 (black), medial deltoid 4
// (white).
constexpr int channelOf(Muscle m) {
  return static_cast<int>(index(m)) + 1;
}

struct Point {
  int duration_us = 0;    // 0..4095
  double current_mA = 0;  // -130..130 in 0.5 mA steps; positive first for a cathodic-leading pulse
};

// The stimulation of one channel: repeated every period, the first `ramp` pulses at rising current.
struct ChannelConfig {
  bool enabled = false;
  int ramp = 0;               // 0..15
  double period_ms = 40.0;    // 0.5..16383 in 0.5 ms steps (the 0.25 ms accuracy flag is not used)
  std::vector<Point> points;  // 1..16
};

// stop_all_channels_on_error: whether an error on one channel stops all of them (ReachStim: yes).
Bytes encodeMlInit(int packet_number, bool stop_all_channels_on_error);
// `channels[i]` is channel i + 1; at most 8. Disabled channels are left out (bit clear, no block).
Result<Bytes> encodeMlUpdate(int packet_number, std::span<const ChannelConfig> channels);
Bytes encodeMlStop(int packet_number);
enum class DataSelection : std::uint8_t { Stimulation = 2, StimulationEightChannels = 3, ChannelStates = 4 };
Bytes encodeMlGetCurrentData(int packet_number, DataSelection selection);

// ReachStim's pulse: current-controlled, biphasic, charge-balanced, rectangular: `current_mA` for
// `phase_us`, a 100 us pause at 0 mA, then `-current_mA` for `phase_us` (SCIENCEMODE.md 7.4). Zero width
// or current is the disabled channel. Repeated every 40 ms (25 Hz, paper 2.3) without ramp.
struct Pulse {
  int phase_us = 0;       // 0 or 20..500 (the paper's pw_max)
  double current_mA = 0;  // 0 or 0.5..127 (the paper's I_max), 0.5 mA steps
  bool operator==(const Pulse&) const = default;
};
inline constexpr int kInterphase_us = 100;
inline constexpr double kReachstimPeriod_ms = 40.0;
// "" when the pulse is within the device's range and the paper's limits; a static text otherwise.
const char* pulseProblem(const Pulse& pulse);
ChannelConfig channelConfigFor(const Pulse& pulse);
// One update for ReachStim's four channels, pulses per channel (channel 1 first).
Result<Bytes> encodeReachstimUpdate(int packet_number, const std::array<Pulse, kReachstimChannels>& pulses);

// The pulse for a charge (uC): the paper 2.3 split rounded down to 1 us and 0.5 mA
// (engine/stimulation/device_pulse.h); below 20 us it is no pulse. Refused: NaN, negative, above
// `max_charge_uC` (calibrated maximum) or above 63.5 uC.
Result<Pulse> pulseForCharge(double charge_uC, double max_charge_uC);

// --- Acknowledgements -----------------------------------------------------------------------------------

// The result byte of every acknowledgement (the device's own codes; SCIENCEMODE.md 7.3).
enum class ResultCode : std::uint8_t {
  Successful = 0,
  TransferError = 1,
  ParameterError = 2,
  ProtocolError = 3,
  UcStimTimeoutError = 4,
  NotInitialized = 7,
  HvError = 8,
  ElectrodeError = 10,
  InvalidCommand = 11,
  PulseTimeoutError = 16,
  Busy = 21,
  PulseLowCurrentError = 28,
};
// Short English name of a result code ("electrode error"), any value (unknown codes: "result N").
const char* resultName(std::uint8_t code);
// Whether a result is the device reporting the patient side (electrodes, pulses it could not deliver):
// a safety stop, not a transient refusal.
bool isDeviceFault(std::uint8_t code);

struct Ack {
  int packet_number = 0;
  Command command = Command::GeneralError;  // the acknowledgement's own number (MlUpdateAck, ...)
  std::uint8_t result = 0;
};
// An acknowledgement frame: one result byte first (GeneralError and UnknownCommand carry none and read as
// a transfer error and an invalid command).
Result<Ack> decodeAck(const Frame& frame);

enum class ChannelState : std::uint8_t { Ok = 0, ElectrodeError = 1, Timeout = 2, LowCurrent = 3 };
struct ChannelStates {
  std::uint8_t result = 0;
  std::array<bool, kDeviceChannels> stimulating{};    // channel i + 1 is stimulating
  std::array<std::uint8_t, kDeviceChannels> state{};  // ChannelState values (others possible)
};
// Ml_get_current_data's acknowledgement for selection 4: result, selection, a bitmap of stimulating
// channels, then four bytes of 4-bit states (channel 1 in the low nibble of the first).
Result<ChannelStates> decodeChannelStates(const Frame& frame);

// --- Low level (examples of the protocol document; not used by the backend) ------------------------------

// high_voltage: 0 default (150 V), 1 off, 2..6 = 30, 60, 90, 120, 150 V.
Result<Bytes> encodeLlInit(int packet_number, int high_voltage);
// channel 0..3 (red, blue, black, white), connector 0..1, 1..16 points.
Result<Bytes> encodeLlChannelConfig(int packet_number, bool enable, int channel, int connector,
                                    std::span<const Point> points);
Bytes encodeLlStop(int packet_number);

}  // namespace reachstim::sciencemode4
