#include "app/link/link_datagram.h"

#include <QMessageAuthenticationCode>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <cmath>

namespace reachstim::link {

namespace {

constexpr std::array<CommandType, 6> kTypes{
    CommandType::EmergencyStop, CommandType::Start,    CommandType::Go,
    CommandType::Stop,          CommandType::MoveHand, CommandType::Status};

QByteArray macHex(QByteArrayView body, const QByteArray& key) {
  return QMessageAuthenticationCode::hash(body.toByteArray(), key, QCryptographicHash::Sha256).toHex();
}

// Every byte compared whatever the first difference, so the time says nothing about how much matched.
bool sameInConstantTime(QByteArrayView a, QByteArrayView b) {
  if (a.size() != b.size()) {
    return false;
  }
  unsigned char diff = 0;
  for (qsizetype i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

Decoded dropped(Verdict verdict, const QString& reason) {
  Decoded d;
  d.verdict = verdict;
  d.reason = reason;
  return d;
}

bool parseSeq(QStringView text, std::uint64_t& seq) {
  if (text.isEmpty() || text.size() > 20) {
    return false;
  }
  for (QChar c : text) {
    if (c < u'0' || c > u'9') {
      return false;  // no sign, no spaces: toULongLong would take " +5"
    }
  }
  bool ok = false;
  seq = text.toULongLong(&ok);  // false on overflow
  return ok;
}

// The attributes of <command>: seq and type always, x y z for move_hand, nothing else.
Decoded parseCommand(const QXmlStreamAttributes& attributes) {
  Decoded d;
  d.verdict = Verdict::Malformed;
  if (!attributes.hasAttribute("seq") || !parseSeq(attributes.value("seq"), d.command.seq)) {
    d.reason = "seq is missing or not an unsigned 64-bit number";
    return d;
  }
  const QStringView type = attributes.value("type");
  bool known = false;
  for (CommandType t : kTypes) {
    if (type == QLatin1StringView(name(t))) {
      d.command.type = t;
      known = true;
    }
  }
  if (!known) {
    d.reason = "unknown command type '" + type.left(32).toString() + "'";
    return d;
  }
  const bool move = d.command.type == CommandType::MoveHand;
  for (const QXmlStreamAttribute& a : attributes) {
    const QStringView n = a.qualifiedName();
    const bool coordinate = n == u"x" || n == u"y" || n == u"z";
    if (n != u"seq" && n != u"type" && !(move && coordinate)) {
      d.reason = "unexpected attribute '" + n.left(32).toString() + "'";
      return d;
    }
  }
  if (move) {
    const char* axes[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < 3; ++i) {
      bool ok = false;
      const double v = attributes.value(axes[i]).toDouble(&ok);
      if (!ok || !std::isfinite(v)) {
        d.reason = QString("move_hand needs a finite %1 in metres").arg(axes[i]);
        return d;
      }
      d.command.position_m[i] = v;
    }
  }
  d.verdict = Verdict::Accepted;
  return d;
}

Decoded parseBody(QByteArrayView body) {
  QXmlStreamReader xml(body.toByteArray());
  Decoded result = dropped(Verdict::Malformed, "no <command> element");
  bool seen = false;
  while (!xml.atEnd()) {
    switch (xml.readNext()) {
      case QXmlStreamReader::StartDocument:
      case QXmlStreamReader::EndDocument:
      case QXmlStreamReader::EndElement:
      case QXmlStreamReader::Comment:
        break;
      case QXmlStreamReader::Characters:
        if (!xml.isWhitespace()) {
          return dropped(Verdict::Malformed, "text in the datagram");
        }
        break;
      case QXmlStreamReader::StartElement:
        if (seen) {
          return dropped(Verdict::Malformed, "more than one element");
        }
        seen = true;
        if (xml.qualifiedName() != u"command" || !xml.namespaceUri().isEmpty() ||
            !xml.namespaceDeclarations().isEmpty()) {
          return dropped(Verdict::Malformed, "the element is not <command>");
        }
        result = parseCommand(xml.attributes());
        if (result.verdict != Verdict::Accepted) {
          return result;
        }
        break;
      case QXmlStreamReader::Invalid:
        break;  // the error below
      default:  // DTD, entity references, processing instructions: never in a command
        return dropped(Verdict::Malformed, "unexpected XML (DTD, entity or processing instruction)");
    }
  }
  if (xml.hasError()) {
    return dropped(Verdict::Malformed, "not well-formed XML: " + xml.errorString().left(60));
  }
  return result;
}

}  // namespace

Decoded decodeDatagram(QByteArrayView datagram, const QByteArray& key) {
  if (datagram.size() > kMaxDatagramBytes) {
    return dropped(Verdict::Oversized,
                   QString("%1 bytes, more than %2").arg(datagram.size()).arg(kMaxDatagramBytes));
  }
  QByteArrayView body = datagram;
  if (!key.isEmpty()) {
    if (datagram.size() <= kMacHexChars || datagram[kMacHexChars] != '\n') {
      return dropped(Verdict::Unauthenticated, "no HMAC line");
    }
    body = datagram.sliced(kMacHexChars + 1);
    if (!sameInConstantTime(datagram.first(kMacHexChars), macHex(body, key))) {
      return dropped(Verdict::Unauthenticated, "the HMAC does not match");
    }
  }
  return parseBody(body);
}

QByteArray frameDatagram(const QByteArray& body, const QByteArray& key) {
  return key.isEmpty() ? body : macHex(body, key) + '\n' + body;
}

QByteArray commandBody(const LinkCommand& command) {
  QByteArray out;
  QXmlStreamWriter xml(&out);
  xml.writeEmptyElement("command");
  xml.writeAttribute("seq", QString::number(command.seq));
  xml.writeAttribute("type", name(command.type));
  if (command.type == CommandType::MoveHand) {
    const char* axes[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < 3; ++i) {
      xml.writeAttribute(axes[i], QString::number(command.position_m[i], 'g', 17));
    }
  }
  xml.writeEndDocument();
  return out.trimmed();  // the writer ends the document with a newline; the body is the element alone
}

QByteArray statusBody(std::uint64_t seq, std::uint64_t ack, const LinkStatus& status) {
  QByteArray out;
  QXmlStreamWriter xml(&out);  // escapes the attribute values
  xml.writeEmptyElement("status");
  xml.writeAttribute("seq", QString::number(seq));
  xml.writeAttribute("ack", QString::number(ack));
  xml.writeAttribute("task", status.task);
  xml.writeAttribute("state", status.state);
  xml.writeAttribute("movement", status.movement);
  xml.writeAttribute("estop", status.estop ? "1" : "0");
  xml.writeEndDocument();
  return out.trimmed();  // the writer ends the document with a newline; the body is the element alone
}

const char* name(CommandType type) {
  switch (type) {
    case CommandType::EmergencyStop:
      return "emergency_stop";
    case CommandType::Start:
      return "start";
    case CommandType::Go:
      return "go";
    case CommandType::Stop:
      return "stop";
    case CommandType::MoveHand:
      return "move_hand";
    case CommandType::Status:
      return "status";
  }
  return "unknown";
}

const char* name(Verdict verdict) {
  switch (verdict) {
    case Verdict::Accepted:
      return "accepted";
    case Verdict::Oversized:
      return "oversized";
    case Verdict::Unauthenticated:
      return "unauthenticated";
    case Verdict::Malformed:
      return "malformed";
    case Verdict::Replayed:
      return "replayed";
  }
  return "unknown";
}

bool ReplayGuard::accept(std::uint64_t seq) {
  if (any_ && seq <= last_) {
    return false;
  }
  any_ = true;
  last_ = seq;
  return true;
}

QJsonObject countsJson(const LinkCounts& c) {
  return {{"accepted", static_cast<qint64>(c.accepted)},
          {"unauthenticated", static_cast<qint64>(c.unauthenticated)},
          {"oversized", static_cast<qint64>(c.oversized)},
          {"malformed", static_cast<qint64>(c.malformed)},
          {"replayed", static_cast<qint64>(c.replayed)}};
}

void LinkCounts::count(Verdict verdict) {
  switch (verdict) {
    case Verdict::Accepted:
      ++accepted;
      break;
    case Verdict::Oversized:
      ++oversized;
      break;
    case Verdict::Unauthenticated:
      ++unauthenticated;
      break;
    case Verdict::Malformed:
      ++malformed;
      break;
    case Verdict::Replayed:
      ++replayed;
      break;
  }
}

}  // namespace reachstim::link
