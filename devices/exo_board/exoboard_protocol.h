#pragma once
// The framed serial protocol between ReachStim and the exoskeleton's microcontroller board
// (docs/EXOBOARD_PROTOCOL.md): the frame encoder, an incremental stream decoder, and the payloads of
// each message type. Qt-free, allocation-free after construction, so both the host and the board
// (and the board's firmware, which may copy it) use the same code.
//
// Threads: every object belongs to one thread at a time; nothing here is shared.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace reachstim::exoboard {

inline constexpr std::uint8_t kStartByte = 0xA5;
inline constexpr std::uint8_t kProtocolMajor = 1;
inline constexpr std::uint8_t kProtocolMinor = 0;
inline constexpr std::size_t kHeaderBytes = 5;  // start, length, type, sequence (2)
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kMaxPayloadBytes = 32;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kCrcBytes;
inline constexpr std::size_t kBoardJoints = 3;

enum class MessageType : std::uint8_t {
  Hello = 0x01,         // both ways
  Sample = 0x02,        // board -> host, 100 Hz; also the board's heartbeat
  BrakeCommand = 0x03,  // host -> board
  BrakeAck = 0x04,      // board -> host
  Heartbeat = 0x05,     // host -> board, every 20 ms
};

// Sample::flags bits.
inline constexpr std::uint8_t kFlagEncoderFault0 = 0x01;  // bit j: joint j's encoder is faulty
inline constexpr std::uint8_t kFlagEncoderFaultMask = 0x07;
inline constexpr std::uint8_t kFlagHostTimeout = 0x08;  // the board locked all brakes (host heartbeat lost)

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial 0xFFFF, no reflection, no final xor.
// Check value: crc16CcittFalse("123456789") == 0x29B1.
std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes) noexcept;

struct Frame {
  MessageType type{};
  std::uint16_t sequence = 0;
  std::uint8_t length = 0;  // payload bytes used
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};

  std::span<const std::uint8_t> bytes() const { return {payload.data(), length}; }
};

// A complete frame on the wire, ready to write.
struct EncodedFrame {
  std::array<std::uint8_t, kMaxFrameBytes> bytes{};
  std::size_t size = 0;

  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

// Any thread; real-time safe. Payloads longer than kMaxPayloadBytes are cut to it (none of ours is).
EncodedFrame encodeFrame(const Frame& frame) noexcept;

// --- Payloads (little-endian on the wire) ---

struct Hello {
  std::uint8_t protocol_major = kProtocolMajor;
  std::uint8_t protocol_minor = kProtocolMinor;
  std::uint8_t role = 0;  // 0 host, 1 board
  std::uint8_t joint_count = kBoardJoints;
  std::uint16_t sample_rate_hz = 0;  // board: its streaming rate; host: 0
  std::uint16_t firmware_version = 0;
};
inline constexpr std::uint8_t kRoleHost = 0;
inline constexpr std::uint8_t kRoleBoard = 1;

struct Sample {
  std::uint64_t time_us = 0;  // board clock, monotonic, microseconds since the board started
  std::array<std::int32_t, kBoardJoints> angle_urad{};
  std::uint8_t brakes_locked = 0;  // bit j: joint j's brake is locked (as the board drives it)
  std::uint8_t flags = 0;          // kFlag...
};

struct BrakeCommand {
  std::uint8_t lock = 0;  // bit j: lock joint j
};

struct BrakeAck {
  std::uint16_t command_sequence = 0;  // the sequence number of the BrakeCommand frame
  std::uint8_t applied = 0;            // what the board now drives (bit j = locked)
};

// Any thread; real-time safe. Build a frame of each message.
Frame makeFrame(const Hello& hello, std::uint16_t sequence) noexcept;
Frame makeFrame(const Sample& sample, std::uint16_t sequence) noexcept;
Frame makeFrame(const BrakeCommand& command, std::uint16_t sequence) noexcept;
Frame makeFrame(const BrakeAck& ack, std::uint16_t sequence) noexcept;
Frame makeHeartbeat(std::uint16_t sequence) noexcept;

// Any thread; real-time safe. The payload of `frame` when it has that type and at least that many bytes
// (longer payloads are accepted: a newer minor version appends fields); nullopt otherwise.
std::optional<Hello> parseHello(const Frame& frame) noexcept;
std::optional<Sample> parseSample(const Frame& frame) noexcept;
std::optional<BrakeCommand> parseBrakeCommand(const Frame& frame) noexcept;
std::optional<BrakeAck> parseBrakeAck(const Frame& frame) noexcept;

// --- Stream decoder ---

struct DecoderCounters {
  std::uint64_t frames = 0;         // frames whose CRC matched
  std::uint64_t crc_errors = 0;     // candidate frames dropped for a CRC mismatch
  std::uint64_t length_errors = 0;  // start bytes followed by a length above kMaxPayloadBytes
  std::uint64_t skipped_bytes = 0;  // bytes discarded while looking for a start byte
};

// Feed it whatever the line delivered, in any pieces; it hands back each frame whose CRC matches.
// After garbage or a bad frame it rescans from the byte after the rejected start byte, so a good frame
// that follows (or hides inside) the garbage is still found. Memory is one frame's worth; any input is
// safe.
class StreamDecoder {
 public:
  // Owner's thread; real-time safe. Consumes bytes until a frame is complete (returned, *consumed says
  // how many bytes were used: call again with the rest) or all bytes are used (nullopt).
  std::optional<Frame> feed(std::span<const std::uint8_t> bytes, std::size_t* consumed) noexcept;

  // Owner's thread; real-time safe. Calls onFrame(const Frame&) for every frame in `bytes`.
  template <typename OnFrame>
  void feedAll(std::span<const std::uint8_t> bytes, OnFrame&& onFrame) {
    while (!bytes.empty()) {
      std::size_t used = 0;
      if (auto frame = feed(bytes, &used)) {
        onFrame(*frame);
      }
      bytes = bytes.subspan(used);
    }
    std::size_t used = 0;
    while (auto frame = feed({}, &used)) {  // frames a resync left complete in the buffer
      onFrame(*frame);
    }
  }

  const DecoderCounters& counters() const noexcept { return counters_; }
  // Bytes held while a frame is incomplete (at most kMaxFrameBytes - 1).
  std::size_t pendingBytes() const noexcept { return size_; }

 private:
  // Drops the buffered start byte and moves the buffer to the next start byte in it (if any).
  void resync() noexcept;
  // Drops the first `count` buffered bytes and any non-start bytes after them.
  void discard(std::size_t count) noexcept;
  // Checks the buffer; a frame when it holds a complete one with a good CRC.
  std::optional<Frame> tryComplete() noexcept;

  std::array<std::uint8_t, kMaxFrameBytes> buffer_{};
  std::size_t size_ = 0;
  DecoderCounters counters_;
};

}  // namespace reachstim::exoboard
