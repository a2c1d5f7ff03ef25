#include "devices/exo_board/exoboard_protocol.h"

#include <algorithm>
#include <cstring>

namespace reachstim::exoboard {

namespace {

void putU16(std::uint8_t* out, std::uint16_t value) {
  out[0] = static_cast<std::uint8_t>(value & 0xFF);
  out[1] = static_cast<std::uint8_t>(value >> 8);
}

void putU32(std::uint8_t* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) {
    out[i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

void putU64(std::uint8_t* out, std::uint64_t value) {
  for (int i = 0; i < 8; ++i) {
    out[i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

std::uint16_t getU16(const std::uint8_t* in) {
  return static_cast<std::uint16_t>(in[0] | (in[1] << 8));
}

std::uint32_t getU32(const std::uint8_t* in) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) {
    value = (value << 8) | in[i];
  }
  return value;
}

std::uint64_t getU64(const std::uint8_t* in) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) {
    value = (value << 8) | in[i];
  }
  return value;
}

Frame emptyFrame(MessageType type, std::uint16_t sequence, std::uint8_t length) {
  Frame frame;
  frame.type = type;
  frame.sequence = sequence;
  frame.length = length;
  return frame;
}

constexpr std::uint8_t kHelloBytes = 8;
constexpr std::uint8_t kSampleBytes = 8 + 4 * kBoardJoints + 2;
constexpr std::uint8_t kBrakeCommandBytes = 1;
constexpr std::uint8_t kBrakeAckBytes = 3;

bool fits(const Frame& frame, MessageType type, std::uint8_t bytes) {
  return frame.type == type && frame.length >= bytes && frame.length <= kMaxPayloadBytes;
}

}  // namespace

std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes) noexcept {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t byte : bytes) {
    crc ^= static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

EncodedFrame encodeFrame(const Frame& frame) noexcept {
  EncodedFrame out;
  const std::size_t length = std::min<std::size_t>(frame.length, kMaxPayloadBytes);
  out.bytes[0] = kStartByte;
  out.bytes[1] = static_cast<std::uint8_t>(length);
  out.bytes[2] = static_cast<std::uint8_t>(frame.type);
  putU16(&out.bytes[3], frame.sequence);
  std::memcpy(&out.bytes[kHeaderBytes], frame.payload.data(), length);
  // The CRC covers everything after the start byte: length, type, sequence and payload.
  const std::uint16_t crc = crc16CcittFalse({out.bytes.data() + 1, kHeaderBytes - 1 + length});
  putU16(&out.bytes[kHeaderBytes + length], crc);
  out.size = kHeaderBytes + length + kCrcBytes;
  return out;
}

Frame makeFrame(const Hello& hello, std::uint16_t sequence) noexcept {
  Frame frame = emptyFrame(MessageType::Hello, sequence, kHelloBytes);
  std::uint8_t* p = frame.payload.data();
  p[0] = hello.protocol_major;
  p[1] = hello.protocol_minor;
  p[2] = hello.role;
  p[3] = hello.joint_count;
  putU16(p + 4, hello.sample_rate_hz);
  putU16(p + 6, hello.firmware_version);
  return frame;
}

Frame makeFrame(const Sample& sample, std::uint16_t sequence) noexcept {
  Frame frame = emptyFrame(MessageType::Sample, sequence, kSampleBytes);
  std::uint8_t* p = frame.payload.data();
  putU64(p, sample.time_us);
  for (std::size_t j = 0; j < kBoardJoints; ++j) {
    putU32(p + 8 + 4 * j, static_cast<std::uint32_t>(sample.angle_urad[j]));
  }
  p[8 + 4 * kBoardJoints] = sample.brakes_locked;
  p[9 + 4 * kBoardJoints] = sample.flags;
  return frame;
}

Frame makeFrame(const BrakeCommand& command, std::uint16_t sequence) noexcept {
  Frame frame = emptyFrame(MessageType::BrakeCommand, sequence, kBrakeCommandBytes);
  frame.payload[0] = command.lock;
  return frame;
}

Frame makeFrame(const BrakeAck& ack, std::uint16_t sequence) noexcept {
  Frame frame = emptyFrame(MessageType::BrakeAck, sequence, kBrakeAckBytes);
  putU16(frame.payload.data(), ack.command_sequence);
  frame.payload[2] = ack.applied;
  return frame;
}

Frame makeHeartbeat(std::uint16_t sequence) noexcept {
  return emptyFrame(MessageType::Heartbeat, sequence, 0);
}

std::optional<Hello> parseHello(const Frame& frame) noexcept {
  if (!fits(frame, MessageType::Hello, kHelloBytes)) {
    return std::nullopt;
  }
  const std::uint8_t* p = frame.payload.data();
  Hello hello;
  hello.protocol_major = p[0];
  hello.protocol_minor = p[1];
  hello.role = p[2];
  hello.joint_count = p[3];
  hello.sample_rate_hz = getU16(p + 4);
  hello.firmware_version = getU16(p + 6);
  return hello;
}

std::optional<Sample> parseSample(const Frame& frame) noexcept {
  if (!fits(frame, MessageType::Sample, kSampleBytes)) {
    return std::nullopt;
  }
  const std::uint8_t* p = frame.payload.data();
  Sample sample;
  sample.time_us = getU64(p);
  for (std::size_t j = 0; j < kBoardJoints; ++j) {
    sample.angle_urad[j] = static_cast<std::int32_t>(getU32(p + 8 + 4 * j));
  }
  sample.brakes_locked = p[8 + 4 * kBoardJoints];
  sample.flags = p[9 + 4 * kBoardJoints];
  return sample;
}

std::optional<BrakeCommand> parseBrakeCommand(const Frame& frame) noexcept {
  if (!fits(frame, MessageType::BrakeCommand, kBrakeCommandBytes)) {
    return std::nullopt;
  }
  return BrakeCommand{frame.payload[0]};
}

std::optional<BrakeAck> parseBrakeAck(const Frame& frame) noexcept {
  if (!fits(frame, MessageType::BrakeAck, kBrakeAckBytes)) {
    return std::nullopt;
  }
  return BrakeAck{getU16(frame.payload.data()), frame.payload[2]};
}

std::optional<Frame> StreamDecoder::feed(std::span<const std::uint8_t> bytes,
                                         std::size_t* consumed) noexcept {
  *consumed = 0;
  // A resync may have left a complete frame in the buffer: hand it out before taking new bytes.
  if (auto frame = tryComplete()) {
    return frame;
  }
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const std::uint8_t byte = bytes[i];
    if (size_ == 0) {
      if (byte != kStartByte) {
        ++counters_.skipped_bytes;
        continue;
      }
    }
    buffer_[size_++] = byte;
    if (auto frame = tryComplete()) {
      *consumed = i + 1;
      return frame;
    }
  }
  *consumed = bytes.size();
  return std::nullopt;
}

std::optional<Frame> StreamDecoder::tryComplete() noexcept {
  while (size_ >= 2) {
    const std::size_t length = buffer_[1];
    if (length > kMaxPayloadBytes) {
      ++counters_.length_errors;
      resync();
      continue;
    }
    const std::size_t need = kHeaderBytes + length + kCrcBytes;
    if (size_ < need) {
      return std::nullopt;
    }
    const std::uint16_t crc = crc16CcittFalse({buffer_.data() + 1, kHeaderBytes - 1 + length});
    if (crc != getU16(&buffer_[kHeaderBytes + length])) {
      ++counters_.crc_errors;
      resync();
      continue;
    }
    Frame frame;
    frame.type = static_cast<MessageType>(buffer_[2]);
    frame.sequence = getU16(&buffer_[3]);
    frame.length = static_cast<std::uint8_t>(length);
    std::memcpy(frame.payload.data(), &buffer_[kHeaderBytes], length);
    // Bytes after the frame (left by a resync) stay for the next call.
    discard(need);
    ++counters_.frames;
    return frame;
  }
  return std::nullopt;
}

void StreamDecoder::resync() noexcept {
  discard(1);  // the rejected start byte (counted by the caller as a CRC or length error)
}

void StreamDecoder::discard(std::size_t count) noexcept {
  std::size_t next = count;
  while (next < size_ && buffer_[next] != kStartByte) {
    ++next;
    ++counters_.skipped_bytes;
  }
  std::memmove(buffer_.data(), buffer_.data() + next, size_ - next);
  size_ -= next;
}

}  // namespace reachstim::exoboard
