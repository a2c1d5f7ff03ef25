#include "app/link/link_listener.h"

#include "app/bedside/arm_system.h"
#include "engine/safety/emergency_stop.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace reachstim::link {

namespace {
constexpr int kPollMs = 50;  // how soon the thread notices the destructor
}

Result<std::unique_ptr<LinkListener>> LinkListener::open(const LinkSpec& spec) {
  const std::string where = "--link udp:" + spec.host + ":" + std::to_string(spec.port);
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return Error{where + ": no UDP socket: " + std::strerror(errno)};
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(spec.port);
  address.sin_addr.s_addr = htonl(spec.ipv4);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return Error{where + ": cannot listen there: " + why};
  }
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  return std::unique_ptr<LinkListener>(new LinkListener(fd, ntohs(address.sin_port), spec.key));
}

LinkListener::LinkListener(int socket, std::uint16_t port, QByteArray key)
    : socket_(socket), port_(port), key_(std::move(key)), thread_([this] { run(); }) {}

LinkListener::~LinkListener() {
  stopping_.store(true, std::memory_order_release);
  thread_.join();
  ::close(socket_);
}

LinkCounts LinkListener::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void LinkListener::attach(bedside::ArmSystem& system, EmergencyStop& stop,
                          std::function<double()> taskClock) {
  std::lock_guard lock(mutex_);
  system_ = &system;
  stop_ = &stop;
  clock_ = std::move(taskClock);
}

void LinkListener::setStandingStop(EmergencyStop* stop) {
  std::lock_guard lock(mutex_);
  standing_ = stop;
  if (!system_) {
    stop_ = stop;
  }
}

std::vector<Event> LinkListener::detach() {
  std::lock_guard lock(mutex_);  // the listener is not inside handle() once this is held
  system_ = nullptr;
  stop_ = standing_;
  clock_ = nullptr;
  return std::exchange(events_, {});
}

void LinkListener::run() {
  char buffer[2 * kMaxDatagramBytes];
  while (!stopping_.load(std::memory_order_acquire)) {
    pollfd waiting{socket_, POLLIN, 0};
    if (::poll(&waiting, 1, kPollMs) <= 0) {
      continue;
    }
    sockaddr_in from{};
    socklen_t fromLength = sizeof from;
    // MSG_TRUNC: the datagram's real length even when it did not fit, so an oversized one is seen as such.
    const ssize_t n = ::recvfrom(socket_, buffer, sizeof buffer, MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &fromLength);
    if (n < 0) {
      continue;
    }
    handle(buffer, static_cast<qsizetype>(n), n > static_cast<ssize_t>(sizeof buffer), &from, fromLength);
    seen_.fetch_add(1, std::memory_order_acq_rel);
  }
}

void LinkListener::handle(const char* data, qsizetype size, bool truncated, const void* from,
                          unsigned fromLength) {
  const QByteArrayView datagram(data, truncated ? static_cast<qsizetype>(2 * kMaxDatagramBytes) : size);
  Decoded decoded = decodeDatagram(datagram, key_);
  if (decoded.verdict == Verdict::Accepted && !replay_.accept(decoded.command.seq)) {
    decoded.verdict = Verdict::Replayed;
    decoded.reason = QString("seq %1 is not above the last accepted").arg(decoded.command.seq);
  }
  std::lock_guard lock(mutex_);
  counts_.count(decoded.verdict);
  if (decoded.verdict != Verdict::Accepted) {
    record(EventKind::Info, QString("link dropped (%1): %2").arg(name(decoded.verdict), decoded.reason));
    return;  // never answered: an answer would tell a forger what works
  }
  act(decoded.command);  // first: a tick that starts after the stamp below has seen the stop
  record(decoded.command.type == CommandType::EmergencyStop ? EventKind::EmergencyStop : EventKind::Info,
         QString("link %1 seq %2").arg(name(decoded.command.type)).arg(decoded.command.seq));
  const QByteArray answer = frameDatagram(statusBody(++answerSeq_, decoded.command.seq, status()), key_);
  ::sendto(socket_, answer.constData(), static_cast<std::size_t>(answer.size()), 0,
           static_cast<const sockaddr*>(from), fromLength);
}

void LinkListener::act(const LinkCommand& command) {
  using bedside::TaskCommand;
  if (command.type == CommandType::EmergencyStop) {
    if (stop_) {
      stop_->raise(EStopSource::Udp);  // the devices stop now, the next tick latches
    }
    return;
  }
  if (!system_) {
    return;
  }
  const tasks::Question asked = system_->question();
  bool posted = true;
  switch (command.type) {
    case CommandType::Start:
      posted = system_->post(TaskCommand::Start);
      break;
    case CommandType::Go:  // as the gaze screen: GO on a hand action reports it done
      posted = system_->post(asked == tasks::Question::HandAction ? TaskCommand::HandActionDone
                                                                  : TaskCommand::AnswerGo);
      break;
    case CommandType::Stop:
      posted = system_->post(TaskCommand::AnswerStop);
      break;
    case CommandType::MoveHand:
      posted =
          system_->post(TaskCommand::MoveHand, -1,
                        Eigen::Vector3d(command.position_m[0], command.position_m[1], command.position_m[2]));
      break;
    case CommandType::EmergencyStop:
    case CommandType::Status:
      break;
  }
  if (!posted) {
    record(EventKind::Info, QString("link %1 refused: the command mailbox is full").arg(name(command.type)));
  }
}

LinkStatus LinkListener::status() const {
  LinkStatus s;
  s.estop = stop_ && stop_->raised();
  if (!system_) {
    s.state = "idle";
    return s;
  }
  s.task = QString::fromUtf8(system_->task().taskName().data(),
                             static_cast<qsizetype>(system_->task().taskName().size()));
  s.state = tasks::name(system_->taskState());
  const int movement = system_->currentMovement();
  if (movement == bedside::ArmSystem::kLinkMovement) {
    s.movement = name(CommandType::MoveHand);
  } else if (movement >= 0) {
    const std::string_view n = system_->task().movementName(movement);
    s.movement = QString::fromUtf8(n.data(), static_cast<qsizetype>(n.size()));
  }
  s.estop = s.estop || system_->safetyLatched();
  return s;
}

void LinkListener::record(EventKind kind, const QString& text) {
  const double now_s = clock_ ? clock_() : 0.0;
  events_.push_back(Event::make(now_s, kind, "%s", text.toUtf8().constData()));
}

}  // namespace reachstim::link
