#pragma once
// `--link udp:HOST:PORT [--link-key FILE]` (docs/MODULE_LINK.md "Options"): where the link listens and
// with which key. HOST is an IPv4 address or `localhost`; an address outside 127.0.0.0/8 needs a key.
// Any thread; allocates.

#include "engine/common/result.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <string>

namespace reachstim::link {

struct LinkSpec {
  std::string host;        // as given
  std::uint32_t ipv4 = 0;  // host byte order
  std::uint16_t port = 0;  // 0: the system picks one (tests read it back)
  QByteArray key;          // empty: unsigned datagrams (loopback only)

  bool loopback() const { return (ipv4 >> 24) == 127; }
};

// Parses `udp:HOST:PORT`; the key is left empty.
Result<LinkSpec> parseLinkSpec(const std::string& spec);

// The key file's bytes without one trailing newline; an empty key is an error.
Result<QByteArray> readLinkKey(const QString& path);

// The spec with the key file (empty path: no key), refused when a key is missing for a non-loopback
// address.
Result<LinkSpec> linkSpecFromOptions(const QString& spec, const QString& keyFile);

}  // namespace reachstim::link
