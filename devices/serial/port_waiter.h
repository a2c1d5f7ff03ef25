#pragma once
// Sleeping until a serial port has bytes to read, a deadline passes, or another thread wakes the
// sleeper: what an I/O thread needs that both reads unsolicited packets and takes work from other
// threads without polling in short slices. QSerialPort's own waitForReadyRead() cannot be woken.
//
// Threads: wait() only from the thread that owns the port; wake() from any thread, real-time safe (one
// write(2) on an eventfd, no lock, no allocation).

#include <chrono>

namespace reachstim::serial {

class PortWaiter {
 public:
  PortWaiter();
  ~PortWaiter();
  PortWaiter(const PortWaiter&) = delete;
  PortWaiter& operator=(const PortWaiter&) = delete;

  bool ok() const { return event_ >= 0; }
  // Any thread; real-time safe. The next (or current) wait() returns at once.
  void wake();
  // Waits at most `timeout` for the descriptor `port_fd` to become readable (or hang up / fail) or for
  // wake(). Returns true when the port needs attention (read it: QSerialPort::waitForReadyRead(0)).
  bool wait(int port_fd, std::chrono::milliseconds timeout);

 private:
  int event_ = -1;
};

}  // namespace reachstim::serial
