#pragma once
// The MUNDUS central controller's UDP/XML interface (docs/MODULE_LINK.md): one datagram in, its verdict
// and command out; one status answer in the same framing. Signed datagrams carry 64 lowercase hex
// characters of HMAC-SHA256(key, BODY), a newline, then BODY; without a key (loopback only) BODY alone.
// BODY is one XML element. Replay (seq must grow) needs state across datagrams: ReplayGuard.
//
// Threading: pure functions and value types; any thread, not real-time safe (they allocate). The link's
// listener thread calls them, never the tick.

#include <QByteArray>
#include <QByteArrayView>
#include <QJsonObject>
#include <QString>

#include <array>
#include <cstdint>

namespace reachstim::link {

inline constexpr qsizetype kMaxDatagramBytes = 1024;  // a longer datagram is dropped as oversized
inline constexpr qsizetype kMacHexChars = 64;         // HMAC-SHA256 in lowercase hex

enum class CommandType { EmergencyStop, Start, Go, Stop, MoveHand, Status };

// Why a datagram was dropped, or that it was accepted; the order of the checks.
enum class Verdict { Accepted, Oversized, Unauthenticated, Malformed, Replayed };

struct LinkCommand {
  std::uint64_t seq = 0;
  CommandType type = CommandType::Status;
  std::array<double, 3> position_m{};  // MoveHand: global frame
};

struct Decoded {
  Verdict verdict = Verdict::Malformed;
  LinkCommand command;  // meaningful when verdict is Accepted
  QString reason;       // one line for the event log when dropped
};

// What a status answer reports (docs/MODULE_LINK.md "Status").
struct LinkStatus {
  QString task;      // the loaded task's name, "" without one
  QString state;     // tasks::name(TaskState), "idle" without a task
  QString movement;  // the running movement's name, "" when none runs
  bool estop = false;
};

// Decodes one datagram: size, then the MAC (with a non-empty key), then the XML. Never checks replay.
Decoded decodeDatagram(QByteArrayView datagram, const QByteArray& key);

// BODY framed for sending: signed with a non-empty key, alone without.
QByteArray frameDatagram(const QByteArray& body, const QByteArray& key);

// The command as XML (for tests and a controller written against this code).
QByteArray commandBody(const LinkCommand& command);
// <status seq="M" ack="N" task=".." state=".." movement=".." estop="0|1"/>
QByteArray statusBody(std::uint64_t seq, std::uint64_t ack, const LinkStatus& status);

// The wire names ("emergency_stop", "move_hand", ...; "accepted", "unauthenticated", ...).
const char* name(CommandType type);
const char* name(Verdict verdict);

// seq must grow strictly from accepted datagram to accepted datagram.
class ReplayGuard {
 public:
  // True (and remembered) when seq is above every seq accepted so far.
  bool accept(std::uint64_t seq);

 private:
  bool any_ = false;
  std::uint64_t last_ = 0;
};

// Dropped and accepted datagrams, by verdict (summary.json "link").
struct LinkCounts {
  std::uint64_t accepted = 0;
  std::uint64_t unauthenticated = 0;
  std::uint64_t oversized = 0;
  std::uint64_t malformed = 0;
  std::uint64_t replayed = 0;

  void count(Verdict verdict);
};

// {"accepted", "unauthenticated", "oversized", "malformed", "replayed"} as numbers.
QJsonObject countsJson(const LinkCounts& counts);

}  // namespace reachstim::link
