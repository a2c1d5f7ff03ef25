#pragma once
// The module link's listener (docs/MODULE_LINK.md): a UDP socket bound to the spec's address and a
// thread of its own that decodes each datagram (link_datagram.h), drops and counts what is oversized,
// unauthenticated, malformed or replayed, and acts on the rest: emergency_stop raises the EmergencyStop
// (EStopSource::Udp) at once from this thread, as the button does, so the next tick latches; start, go,
// stop and move_hand go into the ArmSystem's command mailbox. Every accepted datagram is answered to its
// sender with a signed status. Each datagram, dropped or not, is recorded as an event on the task clock.
//
// Threads: open(), the queries and the destructor on the owner's thread; attach()/detach()
// (bedside::TrialCommander) on the thread that runs the trial; the listener thread does the rest. The
// tick is never involved: it only drains its mailbox and polls the stop flag.

#include "app/bedside/trial_commander.h"
#include "app/link/link_datagram.h"
#include "app/link/link_spec.h"
#include "engine/common/result.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

namespace reachstim::link {

class LinkListener final : public bedside::TrialCommander {
 public:
  // Owner thread. Binds the socket and starts the thread; an error names the address and why.
  static Result<std::unique_ptr<LinkListener>> open(const LinkSpec& spec);
  ~LinkListener() override;
  LinkListener(const LinkListener&) = delete;
  LinkListener& operator=(const LinkListener&) = delete;

  // Any thread. The bound port (the spec's, or the one the system chose for port 0).
  std::uint16_t port() const { return port_; }
  // Any thread. What was counted so far.
  LinkCounts counts() const;
  // Any thread. Datagrams seen so far (accepted or dropped), for tests waiting on the listener.
  std::uint64_t seen() const { return seen_.load(std::memory_order_acquire); }

  // Any thread. The stop an emergency_stop raises while no trial is attached (the GUI's, which the
  // button raises too); without one, only an attached trial's stop can be raised.
  void setStandingStop(EmergencyStop* stop);

  // bedside::TrialCommander. Until attach() (and after detach()) accepted commands are answered with
  // state "idle" and only emergency_stop acts (on the standing stop): there is no task to command.
  void attach(bedside::ArmSystem& system, EmergencyStop& stop, std::function<double()> taskClock) override;
  std::vector<Event> detach() override;

 private:
  LinkListener(int socket, std::uint16_t port, QByteArray key);
  void run();
  void handle(const char* data, qsizetype size, bool truncated, const void* from, unsigned fromLength);
  void act(const LinkCommand& command);
  LinkStatus status() const;
  void record(EventKind kind, const QString& text);

  const int socket_;
  const std::uint16_t port_;
  const QByteArray key_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> seen_{0};
  ReplayGuard replay_;           // listener thread only
  std::uint64_t answerSeq_ = 0;  // listener thread only

  mutable std::mutex mutex_;  // the fields below; never taken by the tick
  LinkCounts counts_;
  bedside::ArmSystem* system_ = nullptr;
  EmergencyStop* stop_ = nullptr;  // the attached trial's, else the standing one
  EmergencyStop* standing_ = nullptr;
  std::function<double()> clock_;
  std::vector<Event> events_;

  std::thread thread_;  // last: starts after everything above exists
};

}  // namespace reachstim::link
