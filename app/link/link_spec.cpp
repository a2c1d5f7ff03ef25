#include "app/link/link_spec.h"

#include <QFile>

#include <arpa/inet.h>

namespace reachstim::link {

Result<LinkSpec> parseLinkSpec(const std::string& spec) {
  const std::string usage =
      "--link must be udp:HOST:PORT (HOST an IPv4 address or localhost), not '" + spec + "'";
  if (spec.rfind("udp:", 0) != 0) {
    return Error{usage};
  }
  const std::string rest = spec.substr(4);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
    return Error{usage};
  }
  LinkSpec out;
  out.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) {
    return Error{usage};
  }
  const unsigned long number = std::stoul(port);
  if (number > 65535) {
    return Error{"--link: port " + port + " is not 0-65535"};
  }
  out.port = static_cast<std::uint16_t>(number);
  in_addr address{};
  if (out.host == "localhost") {
    out.ipv4 = INADDR_LOOPBACK;
  } else if (inet_pton(AF_INET, out.host.c_str(), &address) == 1) {
    out.ipv4 = ntohl(address.s_addr);
  } else {
    return Error{usage};
  }
  return out;
}

Result<QByteArray> readLinkKey(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{"--link-key: cannot read '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  QByteArray key = file.readAll();
  if (key.endsWith('\n')) {
    key.chop(1);
  }
  if (key.isEmpty()) {
    return Error{"--link-key: '" + path.toStdString() + "' holds no key"};
  }
  return key;
}

Result<LinkSpec> linkSpecFromOptions(const QString& spec, const QString& keyFile) {
  auto parsed = parseLinkSpec(spec.toStdString());
  if (!parsed) {
    return parsed;
  }
  if (!keyFile.isEmpty()) {
    auto key = readLinkKey(keyFile);
    if (!key) {
      return Error{key.error()};
    }
    parsed.value().key = *key;
  }
  if (parsed->key.isEmpty() && !parsed->loopback()) {
    return Error{"--link " + spec.toStdString() +
                 ": listening on an address that is not loopback needs --link-key FILE (signed datagrams)"};
  }
  return parsed;
}

}  // namespace reachstim::link
