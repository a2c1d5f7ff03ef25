#include "devices/sciencemode/byte_stuffing.h"

namespace reachstim::sciencemode {

void appendStuffed(std::vector<std::uint8_t>& out, std::uint8_t b) {
  if (needsStuffing(b)) {
    appendForcedStuffed(out, b);
  } else {
    out.push_back(b);
  }
}

void appendForcedStuffed(std::vector<std::uint8_t>& out, std::uint8_t b) {
  out.push_back(kStuffingByte);
  out.push_back(static_cast<std::uint8_t>(b ^ kStuffingKey));
}

std::optional<std::vector<std::uint8_t>> unstuff(std::span<const std::uint8_t> stuffed) {
  std::vector<std::uint8_t> plain;
  plain.reserve(stuffed.size());
  for (std::size_t i = 0; i < stuffed.size(); ++i) {
    const std::uint8_t b = stuffed[i];
    if (b == kStartByte || b == kStopByte) {
      return std::nullopt;
    }
    if (b == kStuffingByte) {
      if (++i == stuffed.size()) {
        return std::nullopt;
      }
      plain.push_back(static_cast<std::uint8_t>(stuffed[i] ^ kStuffingKey));
    } else {
      plain.push_back(b);
    }
  }
  return plain;
}

}  // namespace reachstim::sciencemode
