#pragma once
// The fast mode's runner: a paced handler's ticks on a virtual clock (now = index * 40 ms, exactly as the
// VirtualClockRunner computes it), on a worker thread, `factor` times faster than real time while the
// current activity allows fast-forwarding, at real-time pace otherwise (holding the arm), and never faster
// than the GUI drains: when the loop reports a backlog the thread waits instead of dropping records.
// Because time is virtual, waiting or a slow machine changes nothing in what is computed.
//
// Threads: start(), stop() and the destructor belong to the controlling (GUI) thread; the loop runs on
// the worker. Not a real-time thread: it is for demonstrations and tests on the virtual patient.

#include "engine/runtime/tick_handler.h"

#include <atomic>
#include <thread>

namespace reachstim {

// A tick handler that tells the fast runner how to pace it (app/bedside's ActivityLoop is one).
class PacedTickHandler : public TickHandler {
 public:
  // Runner's thread, between ticks; real-time safe. Whether the current work may run faster than real
  // time, and whether its consumer has fallen behind (the runner then waits instead of dropping records).
  virtual bool fastForward() const noexcept = 0;
  virtual bool backlogged() const noexcept = 0;
};

class FastRunner {
 public:
  // Controlling thread. factor <= 0 = as fast as the simulation goes.
  explicit FastRunner(double factor) : factor_(factor) {}
  // Controlling thread; stops and joins (at most one tick plus one pacing sleep).
  ~FastRunner() { stop(); }
  FastRunner(const FastRunner&) = delete;
  FastRunner& operator=(const FastRunner&) = delete;

  // Controlling thread. The loop must outlive stop().
  void start(PacedTickHandler& loop);
  // Controlling thread. Requests the stop and joins.
  void stop();
  // Any thread.
  bool running() const { return thread_.joinable(); }

 private:
  void run(PacedTickHandler* loop);

  const double factor_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

}  // namespace reachstim
