// What a RehaStim 2 sends over ScienceMode 2, as the host's frame finder reads it: any bytes, in any
// pieces. Properties: the frames found do not depend on how the bytes were split, and each encodes back
// to bytes a fresh finder reads as the same frame.
#include "devices/sciencemode2/sm2_protocol.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

using namespace reachstim::sciencemode2;

namespace {

std::vector<Frame> find(std::span<const std::uint8_t> bytes, std::size_t split) {
  FrameFinder finder;
  std::vector<Frame> frames;
  finder.feed(bytes.first(split), frames);
  finder.feed(bytes.subspan(split), frames);
  return frames;
}

bool same(const Frame& a, const Frame& b) {
  return a.number == b.number && a.command == b.command && a.data == b.data;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  const std::size_t split = bytes.empty() ? 0 : data[0] % (bytes.size() + 1);
  const std::vector<Frame> whole = find(bytes, bytes.size());
  const std::vector<Frame> pieces = find(bytes, split);
  if (whole.size() != pieces.size()) {
    std::abort();
  }
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (!same(whole[i], pieces[i])) {
      std::abort();
    }
    (void)decodeDevicePacket(whole[i]);
    auto encoded = encodeFrame(whole[i].number, whole[i].command, whole[i].data);
    if (!encoded) {
      std::abort();  // a frame that was read must be writable
    }
    const std::vector<Frame> again = find(*encoded, encoded->size());
    if (again.size() != 1 || !same(again[0], whole[i])) {
      std::abort();
    }
  }
  return 0;
}
