// What reaches the module link's UDP port (docs/MODULE_LINK.md): any bytes, with and without a key.
// Properties: an accepted datagram is at most 1024 bytes; with a key it carries the body's true MAC;
// its command written out again decodes to the same command.
#include "app/link/link_datagram.h"

#include <cstdint>
#include <cstdlib>

using namespace reachstim::link;

namespace {

void check(QByteArrayView datagram, const QByteArray& key) {
  const Decoded d = decodeDatagram(datagram, key);
  if (d.verdict != Verdict::Accepted) {
    return;
  }
  if (datagram.size() > kMaxDatagramBytes) {
    std::abort();
  }
  if (!key.isEmpty()) {
    const QByteArray body = datagram.sliced(kMacHexChars + 1).toByteArray();
    if (frameDatagram(body, key) != datagram) {
      std::abort();
    }
  }
  const Decoded again = decodeDatagram(frameDatagram(commandBody(d.command), key), key);
  if (again.verdict != Verdict::Accepted || again.command.seq != d.command.seq ||
      again.command.type != d.command.type || again.command.position_m != d.command.position_m) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QByteArrayView datagram(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
  check(datagram, {});
  check(datagram, "fuzz-key");
  // The body alone, signed correctly: the XML parser sees every input the MAC would otherwise stop.
  if (size <= static_cast<std::size_t>(kMaxDatagramBytes)) {
    check(frameDatagram(datagram.toByteArray(), "fuzz-key"), "fuzz-key");
  }
  return 0;
}
