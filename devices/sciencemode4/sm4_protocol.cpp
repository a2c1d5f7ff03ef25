#include "devices/sciencemode4/sm4_protocol.h"

#include "devices/sciencemode/byte_stuffing.h"
#include "engine/stimulation/device_pulse.h"

#include <cmath>
#include <string>

namespace reachstim::sciencemode4 {

namespace {

using sciencemode::appendForcedStuffed;
using sciencemode::appendStuffed;
using sciencemode::kStartByte;
using sciencemode::kStopByte;
using sciencemode::kStuffingByte;
using sciencemode::kStuffingKey;

constexpr int kCurrentOffsetCode = 300;  // point current code = 2 * I[mA] + 300

bool onStep(double current_mA) {
  const double halves = current_mA / kCurrentStep_mA;
  return std::isfinite(halves) && halves == std::round(halves);
}

// The four bytes of a point: duration 12 bits, current code 10 bits, 10 reserved bits (0).
void appendPoint(Bytes& out, const Point& p) {
  const auto t = static_cast<unsigned>(p.duration_us);
  const auto c = static_cast<unsigned>(std::lround(2.0 * p.current_mA) + kCurrentOffsetCode);
  out.push_back(static_cast<std::uint8_t>(t >> 4));
  out.push_back(static_cast<std::uint8_t>(((t << 4) & 0xF0) | ((c >> 6) & 0x0F)));
  out.push_back(static_cast<std::uint8_t>((c << 2) & 0xFC));
  out.push_back(0);
}

std::string pointProblem(const Point& p) {
  if (p.duration_us < 0 || p.duration_us > kPointDurationMax_us) {
    return "point duration " + std::to_string(p.duration_us) + " us is outside 0..4095 us";
  }
  if (!std::isfinite(p.current_mA) || std::fabs(p.current_mA) > kCurrentMax_mA) {
    return "point current " + std::to_string(p.current_mA) + " mA is outside -130..130 mA";
  }
  if (!onStep(p.current_mA)) {
    return "point current " + std::to_string(p.current_mA) + " mA is not a multiple of 0.5 mA";
  }
  return "";
}

std::string pointsProblem(std::span<const Point> points) {
  if (points.empty() || points.size() > kMaxPoints) {
    return std::to_string(points.size()) + " points (1..16)";
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::string problem = pointProblem(points[i]); !problem.empty()) {
      return "point " + std::to_string(i + 1) + ": " + problem;
    }
  }
  return "";
}

Bytes frameOf(int packet_number, Command command, std::span<const std::uint8_t> data = {}) {
  return encodeFrame(packet_number, command, data).value();  // callers keep to the limits
}

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (std::uint8_t b : bytes) {
    crc ^= static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

Result<Bytes> encodeFrame(int packet_number, Command command, std::span<const std::uint8_t> data) {
  const auto number = static_cast<unsigned>(command);
  if (packet_number < 0 || packet_number >= kPacketNumberModulo) {
    return Error{"ScienceMode 4: packet number " + std::to_string(packet_number) + " is outside 0..63"};
  }
  if (number > 1023) {
    return Error{"ScienceMode 4: command " + std::to_string(number) + " is outside 0..1023"};
  }
  Bytes payload;  // stuffed, from index 9 on
  payload.reserve(2 * (2 + data.size()));
  appendStuffed(payload, static_cast<std::uint8_t>((packet_number << 2) | ((number >> 8) & 3)));
  appendStuffed(payload, static_cast<std::uint8_t>(number & 0xFF));
  for (std::uint8_t b : data) {
    appendStuffed(payload, b);
  }
  const std::size_t length = kHeaderSize + payload.size() + 1;
  if (length > kMaxFrameSize) {
    return Error{"ScienceMode 4: a frame of " + std::to_string(length) + " bytes (at most 1200)"};
  }
  const std::uint16_t crc = crc16(payload);
  Bytes frame;
  frame.reserve(length);
  frame.push_back(kStartByte);
  appendForcedStuffed(frame, static_cast<std::uint8_t>(length >> 8));
  appendForcedStuffed(frame, static_cast<std::uint8_t>(length & 0xFF));
  appendForcedStuffed(frame, static_cast<std::uint8_t>(crc >> 8));
  appendForcedStuffed(frame, static_cast<std::uint8_t>(crc & 0xFF));
  frame.insert(frame.end(), payload.begin(), payload.end());
  frame.push_back(kStopByte);
  return frame;
}

Result<Frame> decodeFrame(std::span<const std::uint8_t> wire) {
  if (wire.size() < kMinFrameSize || wire.size() > kMaxFrameSize) {
    return Error{"ScienceMode 4 frame of " + std::to_string(wire.size()) + " bytes (12..1200)"};
  }
  if (wire.front() != kStartByte || wire.back() != kStopByte) {
    return Error{"ScienceMode 4 frame without its start or stop byte"};
  }
  for (std::size_t i = 1; i < kHeaderSize; i += 2) {
    if (wire[i] != kStuffingByte) {
      return Error{"ScienceMode 4 frame header not stuffed at byte " + std::to_string(i)};
    }
  }
  const auto header = [&](std::size_t i) { return static_cast<unsigned>(wire[i] ^ kStuffingKey); };
  const unsigned length = (header(2) << 8) | header(4);
  if (length != wire.size()) {
    return Error{"ScienceMode 4 frame says " + std::to_string(length) + " bytes, has " +
                 std::to_string(wire.size())};
  }
  const std::span<const std::uint8_t> stuffed = wire.subspan(kHeaderSize, wire.size() - kHeaderSize - 1);
  const unsigned crc = (header(6) << 8) | header(8);
  if (crc != crc16(stuffed)) {
    return Error{"ScienceMode 4 frame with a wrong CRC"};
  }
  auto plain = sciencemode::unstuff(stuffed);
  if (!plain || plain->size() < 2) {
    return Error{"ScienceMode 4 frame with broken stuffing or no command"};
  }
  Frame frame;
  frame.packet_number = (*plain)[0] >> 2;
  frame.command = static_cast<Command>((((*plain)[0] & 3U) << 8) | (*plain)[1]);
  frame.data.assign(plain->begin() + 2, plain->end());
  return frame;
}

Bytes encodeMlInit(int packet_number, bool stop_all_channels_on_error) {
  const std::uint8_t data[] = {static_cast<std::uint8_t>(stop_all_channels_on_error ? 1 : 0)};
  return frameOf(packet_number, Command::MlInit, data);
}

Result<Bytes> encodeMlUpdate(int packet_number, std::span<const ChannelConfig> channels) {
  if (channels.size() > kDeviceChannels) {
    return Error{"ScienceMode 4 update: " + std::to_string(channels.size()) + " channels (at most 8)"};
  }
  Bytes data{0};
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelConfig& c = channels[i];
    if (!c.enabled) {
      continue;
    }
    const std::string where = "ScienceMode 4 update, channel " + std::to_string(i + 1) + ": ";
    if (c.ramp < 0 || c.ramp > 15) {
      return Error{where + "ramp " + std::to_string(c.ramp) + " is outside 0..15"};
    }
    const double code = c.period_ms * 2.0;  // 0.5 ms steps
    if (!std::isfinite(code) || code != std::round(code) || code < 1.0 || code > 32766.0) {
      return Error{where + "period " + std::to_string(c.period_ms) +
                   " ms is not 0.5..16383 ms in 0.5 ms steps"};
    }
    if (std::string problem = pointsProblem(c.points); !problem.empty()) {
      return Error{where + problem};
    }
    data[0] |= static_cast<std::uint8_t>(1U << i);
    data.push_back(static_cast<std::uint8_t>(((c.points.size() - 1) << 4) | static_cast<unsigned>(c.ramp)));
    const auto period = static_cast<unsigned>(code) << 1;  // LSB 0: 0.5 ms accuracy
    data.push_back(static_cast<std::uint8_t>(period >> 8));
    data.push_back(static_cast<std::uint8_t>(period & 0xFF));
    for (const Point& p : c.points) {
      appendPoint(data, p);
    }
  }
  return encodeFrame(packet_number, Command::MlUpdate, data);
}

Bytes encodeMlStop(int packet_number) {
  return frameOf(packet_number, Command::MlStop);
}

Bytes encodeMlGetCurrentData(int packet_number, DataSelection selection) {
  const std::uint8_t data[] = {static_cast<std::uint8_t>(selection)};
  return frameOf(packet_number, Command::MlGetCurrentData, data);
}

const char* pulseProblem(const Pulse& pulse) {
  if (pulse.phase_us == 0 && pulse.current_mA == 0.0) {
    return "";
  }
  if (pulse.phase_us < kPhaseMin_us || pulse.phase_us > static_cast<int>(stimulation::kPulseWidthMax_us)) {
    return "pulse width must be 0 or 20..500 us";
  }
  if (!(pulse.current_mA > 0.0) || pulse.current_mA > stimulation::kCurrentMax_mA) {
    return "current must be 0 or within 0.5..127 mA";
  }
  if (!onStep(pulse.current_mA)) {
    return "current must be a multiple of 0.5 mA";
  }
  return "";
}

ChannelConfig channelConfigFor(const Pulse& pulse) {
  ChannelConfig c;
  c.enabled = pulse.phase_us > 0 && pulse.current_mA > 0.0;
  c.ramp = 0;
  c.period_ms = kReachstimPeriod_ms;
  if (c.enabled) {
    c.points = {
        {pulse.phase_us, pulse.current_mA}, {kInterphase_us, 0.0}, {pulse.phase_us, -pulse.current_mA}};
  }
  return c;
}

Result<Bytes> encodeReachstimUpdate(int packet_number, const std::array<Pulse, kReachstimChannels>& pulses) {
  std::array<ChannelConfig, kReachstimChannels> channels;
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    if (const char* problem = pulseProblem(pulses[i]); *problem != '\0') {
      return Error{"ScienceMode 4 update, channel " + std::to_string(i + 1) + ": " + problem};
    }
    channels[i] = channelConfigFor(pulses[i]);
  }
  return encodeMlUpdate(packet_number, channels);
}

Result<Pulse> pulseForCharge(double charge_uC, double max_charge_uC) {
  const stimulation::DeviceSteps steps{kPhaseMin_us, 1.0, kCurrentStep_mA, stimulation::kCurrentMax_mA};
  auto split = stimulation::devicePulseForCharge(charge_uC, max_charge_uC, steps);
  if (!split) {
    return Error{split.error()};
  }
  return Pulse{static_cast<int>(std::lround(split->pulse_width_us)), split->current_mA};
}

const char* resultName(std::uint8_t code) {
  switch (static_cast<ResultCode>(code)) {
    case ResultCode::Successful:
      return "successful";
    case ResultCode::TransferError:
      return "transfer error";
    case ResultCode::ParameterError:
      return "parameter error";
    case ResultCode::ProtocolError:
      return "protocol error";
    case ResultCode::UcStimTimeoutError:
      return "stimulation processor timeout";
    case ResultCode::NotInitialized:
      return "not initialised";
    case ResultCode::HvError:
      return "high voltage error";
    case ResultCode::ElectrodeError:
      return "electrode error";
    case ResultCode::InvalidCommand:
      return "invalid command";
    case ResultCode::PulseTimeoutError:
      return "pulse timeout";
    case ResultCode::Busy:
      return "busy";
    case ResultCode::PulseLowCurrentError:
      return "pulse low current";
  }
  return "another error";
}

bool isDeviceFault(std::uint8_t code) {
  const auto r = static_cast<ResultCode>(code);
  return r == ResultCode::ElectrodeError || r == ResultCode::PulseTimeoutError ||
         r == ResultCode::PulseLowCurrentError;
}

Result<Ack> decodeAck(const Frame& frame) {
  Ack ack;
  ack.packet_number = frame.packet_number;
  ack.command = frame.command;
  if (frame.command == Command::GeneralError) {
    ack.result = static_cast<std::uint8_t>(ResultCode::TransferError);
    return ack;
  }
  if (frame.command == Command::UnknownCommand) {
    ack.result = static_cast<std::uint8_t>(ResultCode::InvalidCommand);
    return ack;
  }
  if (frame.data.empty()) {
    return Error{"ScienceMode 4 acknowledgement without a result"};
  }
  ack.result = frame.data[0];
  return ack;
}

Result<ChannelStates> decodeChannelStates(const Frame& frame) {
  if (frame.command != Command::MlGetCurrentDataAck) {
    return Error{"ScienceMode 4: not an Ml_get_current_data acknowledgement"};
  }
  ChannelStates s;
  if (frame.data.empty()) {
    return Error{"ScienceMode 4 current data without a result"};
  }
  s.result = frame.data[0];
  if (s.result != 0 && frame.data.size() < 2) {
    return s;  // a refusal carries no data
  }
  if (frame.data.size() < 7 || frame.data[1] != static_cast<std::uint8_t>(DataSelection::ChannelStates)) {
    return Error{"ScienceMode 4 current data is not the channel states (selection 4, 7 bytes)"};
  }
  for (int i = 0; i < kDeviceChannels; ++i) {
    s.stimulating[i] = ((frame.data[2] >> i) & 1U) != 0;
    const std::uint8_t b = frame.data[3 + i / 2];
    s.state[i] = static_cast<std::uint8_t>(i % 2 == 0 ? (b & 0x0F) : (b >> 4));
  }
  return s;
}

Result<Bytes> encodeLlInit(int packet_number, int high_voltage) {
  if (high_voltage < 0 || high_voltage > 6) {
    return Error{"ScienceMode 4 Ll_init: high voltage code " + std::to_string(high_voltage) +
                 " is outside 0..6"};
  }
  const std::uint8_t data[] = {static_cast<std::uint8_t>(high_voltage << 1)};
  return encodeFrame(packet_number, Command::LlInit, data);
}

Result<Bytes> encodeLlChannelConfig(int packet_number, bool enable, int channel, int connector,
                                    std::span<const Point> points) {
  if (channel < 0 || channel > 3 || connector < 0 || connector > 1) {
    return Error{"ScienceMode 4 Ll_channel_config: channel 0..3 and connector 0..1"};
  }
  if (std::string problem = pointsProblem(points); !problem.empty()) {
    return Error{"ScienceMode 4 Ll_channel_config: " + problem};
  }
  Bytes data{static_cast<std::uint8_t>((enable ? 0x80 : 0) | (channel << 5) | (connector << 4) |
                                       static_cast<int>(points.size() - 1))};
  for (const Point& p : points) {
    appendPoint(data, p);
  }
  return encodeFrame(packet_number, Command::LlChannelConfig, data);
}

Bytes encodeLlStop(int packet_number) {
  return frameOf(packet_number, Command::LlStop);
}

}  // namespace reachstim::sciencemode4
