#pragma once
// The I/O thread of a serial-line device backend (docs/SCIENCEMODE.md 5.6): the skeleton the ScienceMode
// backends share, so each keeps only its protocol (encode, decode, keep-alive).
//   - start() runs a QThread that opens and configures the port, asks for the 1 ms latency timer and runs
//     the backend's session, which answers through a promise whether the device is there; start() waits.
//   - The hand-off between the threads: one mutex, held only to copy a command or a flag, never during
//     I/O; a stop request (taken before any pending command) and the quit flag; wake() for both ways an
//     I/O thread sleeps (a condition variable, or a PortWaiter on the port).
//   - The connection: connected(), the first reason the port vanished, giving it up, the disconnect or
//     refusal shown by describe().
// stop() (the backend's destructor) sets the quit flag, wakes the thread and joins it; the session sends
// the protocol's stop when it sees quitting().
//
// Threads: the hand-off and connected() from any thread; "I/O thread" members only from the session.

#include "devices/serial/port_waiter.h"
#include "devices/serial/serial_settings.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>

class QLoggingCategory;
class QSerialPort;
class QThread;

namespace reachstim::serial {

using IoClock = std::chrono::steady_clock;

// Milliseconds left until `deadline`, rounded up; 0 once it passed.
int msUntil(IoClock::time_point deadline);

class IoThread {
 public:
  // How the session sleeps: on the condition variable (waitForWork) or on the port (waiter()).
  enum class Sleeps { OnCondition, OnPort };
  // Runs on the I/O thread with the port open and configured: answers `opened` ("" or why the device
  // cannot be used), then serves until quitting(). The port closes when it returns.
  using Session = std::function<void(QSerialPort& port, std::promise<std::string>& opened)>;

  // `device` names it in errors and descriptions ("RehaStim 1"), `path` is the port, `log` its category.
  IoThread(std::string device, std::string path, const QLoggingCategory& log, Sleeps sleeps);
  ~IoThread();  // stop()
  IoThread(const IoThread&) = delete;
  IoThread& operator=(const IoThread&) = delete;

  // Not the tick. Starts the thread and blocks until the session answered: "" or "DEVICE: why not" (the
  // thread has ended then).
  std::string start(const SerialSettings& line, Session session);
  // Not the tick nor the I/O thread. Sets quitting() and joins; idempotent.
  void stop();

  const std::string& path() const { return path_; }
  const QLoggingCategory& log() const { return log_; }

  // The hand-off's lock; the backend guards its own shared fields with it too.
  std::mutex& mutex() const { return mutex_; }
  // Under mutex().
  bool quitting() const { return quit_; }
  // Any thread; real-time safe. Wakes the I/O thread's sleep, whichever it is.
  void wake();
  // Any thread; real-time safe (a flag under the lock, and wake()).
  void requestStop();
  // Under mutex(): a stop is due (the caller wakes the thread unless it is the I/O thread).
  void markStop() { stop_.store(true, std::memory_order_release); }
  // Any thread; for a wait that gives way to a stop request.
  bool stopRequested() const { return stop_.load(std::memory_order_acquire); }
  // Under mutex(): whether a stop was requested, clearing the request.
  bool takeStop() { return stop_.exchange(false, std::memory_order_acq_rel); }
  // I/O thread, `lock` held on mutex(): sleeps at most `timeout` until quitting, a stop request or
  // `ready()`.
  template <class Ready>
  void waitForWork(std::unique_lock<std::mutex>& lock, std::chrono::milliseconds timeout, Ready ready) {
    wake_.wait_for(lock, timeout, [&] { return quit_ || stopRequested() || ready(); });
  }
  // For Sleeps::OnPort: the I/O thread sleeps here on its port; wake() wakes it.
  PortWaiter& waiter() { return waiter_; }

  // Any thread; real-time safe.
  bool connected() const { return connected_.load(std::memory_order_acquire); }
  void setConnected(bool on) { connected_.store(on, std::memory_order_release); }
  // Under mutex(): the disconnect reason or the last refusal, for describe().
  void setProblem(std::string why) { problem_ = std::move(why); }
  // Any thread; locks. "DEVICE on PATH", ": disconnected" when it is, and the problem in brackets.
  std::string describe() const;

  // I/O thread. Whether the port works now; the first failure is kept as vanished().
  bool portOk(QSerialPort& port);
  const std::string& vanished() const { return vanished_; }
  // I/O thread. Gives the port up for `why` (kept only if it is the first reason).
  void setVanished(std::string why);
  // I/O thread. Writes `size` bytes and waits until they left or `deadline` passed; false when the port
  // failed meanwhile.
  bool writeBefore(QSerialPort& port, const void* data, std::size_t size, IoClock::time_point deadline);
  // I/O thread. Logs why the port vanished, closes it and shows the backend disconnected; the session
  // then fails what waits (under mutex(), with setProblem(vanished())).
  void giveUp(QSerialPort& port);

 private:
  const std::string device_;
  const std::string path_;
  const QLoggingCategory& log_;
  const Sleeps sleeps_;
  PortWaiter waiter_;
  std::unique_ptr<QThread> thread_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;              // under mutex_
  std::string problem_;            // under mutex_
  std::atomic<bool> stop_{false};  // set under mutex_, read by waits that give way to it
  std::atomic<bool> connected_{false};
  std::string vanished_;  // I/O thread
};

}  // namespace reachstim::serial
