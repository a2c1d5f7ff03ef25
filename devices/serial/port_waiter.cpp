#include "devices/serial/port_waiter.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdint>

namespace reachstim::serial {

PortWaiter::PortWaiter() : event_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}

PortWaiter::~PortWaiter() {
  if (event_ >= 0) {
    ::close(event_);
  }
}

void PortWaiter::wake() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(event_, &one, sizeof one);
}

bool PortWaiter::wait(int port_fd, std::chrono::milliseconds timeout) {
  pollfd fds[2] = {{port_fd, POLLIN, 0}, {event_, POLLIN, 0}};
  const int ms = timeout.count() < 0 ? 0 : static_cast<int>(timeout.count());
  if (::poll(fds, 2, ms) <= 0) {
    return false;
  }
  if (fds[1].revents & POLLIN) {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(event_, &count, sizeof count);
  }
  return (fds[0].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL)) != 0;
}

}  // namespace reachstim::serial
