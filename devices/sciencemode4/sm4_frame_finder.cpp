#include "devices/sciencemode4/sm4_frame_finder.h"

#include "devices/sciencemode/byte_stuffing.h"

#include <utility>

namespace reachstim::sciencemode4 {

void FrameFinder::reject(std::string why) {
  ++rejected_;
  lastProblem_ = std::move(why);
  buffer_.clear();
}

std::optional<Frame> FrameFinder::push(std::uint8_t byte) {
  const std::size_t index = buffer_.size();  // where this byte would go
  const bool headerValue = index >= 2 && index < kHeaderSize && index % 2 == 0;
  if (byte == sciencemode::kStartByte && !headerValue) {
    if (!buffer_.empty()) {
      reject("a frame cut short by the next start byte");
    }
    buffer_.push_back(byte);
    return std::nullopt;
  }
  if (buffer_.empty()) {
    ++skipped_;
    return std::nullopt;
  }
  if (index < kHeaderSize && index % 2 == 1 && byte != sciencemode::kStuffingByte) {
    reject("a frame header without its stuffing bytes");
    ++skipped_;
    return std::nullopt;
  }
  buffer_.push_back(byte);
  if (byte == sciencemode::kStopByte && index >= kHeaderSize) {
    auto frame = decodeFrame(buffer_);
    if (!frame) {
      reject(frame.error());
      return std::nullopt;
    }
    buffer_.clear();
    return std::move(frame.value());
  }
  if (buffer_.size() >= kMaxFrameSize) {
    reject("a frame longer than 1200 bytes");
  }
  return std::nullopt;
}

}  // namespace reachstim::sciencemode4
