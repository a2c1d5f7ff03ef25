#include "devices/sciencemode4/sm4_frame_finder.h"

#include "devices/sciencemode/byte_stuffing.h"

#include <utility>

namespace reachstim::sciencemode4 {

void FrameFinder::reject(std::string why) {
  ++rejected_;
  lastProblem_ = std::move(why);
  // Look again at everything after the failed start byte, before the bytes not yet seen.
  input_.insert(input_.begin() + static_cast<std::ptrdiff_t>(inputAt_), buffer_.begin() + 1, buffer_.end());
  buffer_.clear();
}

void FrameFinder::feed(std::span<const std::uint8_t> bytes) {
  input_.insert(input_.end(), bytes.begin(), bytes.end());
  while (inputAt_ < input_.size()) {
    step(input_[inputAt_++]);
  }
  input_.clear();
  inputAt_ = 0;
}

std::optional<Frame> FrameFinder::take() {
  if (found_.empty()) {
    return std::nullopt;
  }
  Frame f = std::move(found_.front());
  found_.pop_front();
  return f;
}

void FrameFinder::step(std::uint8_t byte) {
  const std::size_t index = buffer_.size();  // where this byte would go
  const bool headerValue = index >= 2 && index < kHeaderSize && index % 2 == 0;
  if (byte == sciencemode::kStartByte && !headerValue && !buffer_.empty()) {
    --inputAt_;  // this start byte is looked at again after the cut frame's bytes
    reject("a frame cut short by the next start byte");
    return;
  }
  if (byte == sciencemode::kStartByte && buffer_.empty()) {
    buffer_.push_back(byte);
    return;
  }
  if (buffer_.empty()) {
    ++skipped_;
    return;
  }
  buffer_.push_back(byte);
  if (index < kHeaderSize && index % 2 == 1 && byte != sciencemode::kStuffingByte) {
    reject("a frame header without its stuffing bytes");
    return;
  }
  if (byte == sciencemode::kStopByte && index >= kHeaderSize) {
    auto frame = decodeFrame(buffer_);
    if (!frame) {
      reject(frame.error());
      return;
    }
    buffer_.clear();
    found_.push_back(std::move(frame.value()));
    return;
  }
  if (buffer_.size() >= kMaxFrameSize) {
    reject("a frame longer than 1200 bytes");
  }
}

}  // namespace reachstim::sciencemode4
