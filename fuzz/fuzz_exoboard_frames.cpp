// What the exoskeleton board's line delivers to the host (and the host's to the board): any bytes, in
// any pieces. Properties: the frames found do not depend on how the bytes were split; every frame found
// encodes back to bytes a fresh decoder finds again unchanged; the decoder never holds a whole frame.
#include "devices/exo_board/exoboard_protocol.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace reachstim::exoboard;

namespace {

bool same(const Frame& a, const Frame& b) {
  return a.type == b.type && a.sequence == b.sequence && a.length == b.length &&
         std::memcmp(a.payload.data(), b.payload.data(), a.length) == 0;
}

std::vector<Frame> decode(std::span<const std::uint8_t> bytes, std::size_t split) {
  StreamDecoder decoder;
  std::vector<Frame> frames;
  const auto keep = [&](const Frame& f) {
    frames.push_back(f);
    // Every payload parser takes any frame.
    (void)parseHello(f);
    (void)parseSample(f);
    (void)parseBrakeCommand(f);
    (void)parseBrakeAck(f);
  };
  decoder.feedAll(bytes.first(split), keep);
  decoder.feedAll(bytes.subspan(split), keep);
  if (decoder.pendingBytes() >= kMaxFrameBytes) {
    std::abort();
  }
  return frames;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  const std::size_t split = bytes.empty() ? 0 : data[0] % (bytes.size() + 1);
  const std::vector<Frame> whole = decode(bytes, bytes.size());
  const std::vector<Frame> pieces = decode(bytes, split);
  if (whole.size() != pieces.size()) {
    std::abort();
  }
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (!same(whole[i], pieces[i])) {
      std::abort();
    }
    const EncodedFrame encoded = encodeFrame(whole[i]);
    const std::vector<Frame> again = decode(encoded.view(), encoded.size);
    if (again.size() != 1 || !same(again[0], whole[i])) {
      std::abort();
    }
  }
  return 0;
}
