#pragma once
// The byte stuffing ScienceMode 2 and ScienceMode 3/4 share (docs/SCIENCEMODE.md 6.2, 7.2): a frame starts
// with 0xF0 and ends with 0x0F, so inside it any 0xF0, 0x0F or 0x81 is sent as the stuffing byte 0x81
// followed by the byte XOR the key 0x55 (0xF0 -> 81 A5). Which bytes of a frame are stuffed, and what
// the checksum covers, differ per protocol and live with each protocol.
//
// Threads: any; pure functions. appendStuffed() allocates only when `out` grows past its capacity.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace reachstim::sciencemode {

inline constexpr std::uint8_t kStartByte = 0xF0;
inline constexpr std::uint8_t kStopByte = 0x0F;
inline constexpr std::uint8_t kStuffingByte = 0x81;
inline constexpr std::uint8_t kStuffingKey = 0x55;

constexpr bool needsStuffing(std::uint8_t b) {
  return b == kStartByte || b == kStopByte || b == kStuffingByte;
}

// Appends `b`, stuffed when it must be.
void appendStuffed(std::vector<std::uint8_t>& out, std::uint8_t b);
// Appends `b` always as the two-byte stuffed form (SM2 sends its checksum and length that way).
void appendForcedStuffed(std::vector<std::uint8_t>& out, std::uint8_t b);
// The bytes between a frame's start and stop bytes, unstuffed; nullopt when a stuffing byte is the
// last byte, or a raw start or stop byte appears inside (a torn or corrupt frame).
std::optional<std::vector<std::uint8_t>> unstuff(std::span<const std::uint8_t> stuffed);

}  // namespace reachstim::sciencemode
