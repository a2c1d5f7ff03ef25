// What a RehaMove 3 / P24 sends over ScienceMode 4, as the host's frame finder reads it: any bytes, in
// any pieces. Properties: the frames found do not depend on how the bytes were split; each encodes back
// to a frame that decodes to the same packet number, command and data; decoding any bytes never crashes.
#include "devices/sciencemode4/sm4_frame_finder.h"
#include "devices/sciencemode4/sm4_protocol.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

using namespace reachstim::sciencemode4;

namespace {

std::vector<Frame> find(std::span<const std::uint8_t> bytes, std::size_t split) {
  FrameFinder finder;
  std::vector<Frame> frames;
  finder.feed(bytes.first(split));
  while (auto f = finder.take()) {
    frames.push_back(*f);
  }
  finder.feed(bytes.subspan(split));
  while (auto f = finder.take()) {
    frames.push_back(*f);
  }
  return frames;
}

bool same(const Frame& a, const Frame& b) {
  return a.packet_number == b.packet_number && a.command == b.command && a.data == b.data;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  (void)decodeFrame(bytes);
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
    auto encoded = encodeFrame(whole[i].packet_number, whole[i].command, whole[i].data);
    if (!encoded) {
      std::abort();
    }
    auto decoded = decodeFrame(*encoded);
    if (!decoded || !same(*decoded, whole[i])) {
      std::abort();
    }
  }
  return 0;
}
