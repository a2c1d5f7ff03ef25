#include "devices/serial/pseudo_terminal.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace reachstim::serial {

Result<PseudoTerminal> PseudoTerminal::open() {
  termios raw{};
  cfmakeraw(&raw);
  char name[256] = {};
  PseudoTerminal pty;
  if (::openpty(&pty.master_, &pty.slave_, name, &raw, nullptr) != 0) {
    pty.master_ = pty.slave_ = -1;
    return Error{std::string("cannot open a pseudo-terminal: ") + std::strerror(errno)};
  }
  ::fcntl(pty.master_, F_SETFL, ::fcntl(pty.master_, F_GETFL) | O_NONBLOCK);
  pty.path_ = name;
  return pty;
}

PseudoTerminal::PseudoTerminal(PseudoTerminal&& other) noexcept
    : master_(std::exchange(other.master_, -1)),
      slave_(std::exchange(other.slave_, -1)),
      path_(std::move(other.path_)) {}

PseudoTerminal& PseudoTerminal::operator=(PseudoTerminal&& other) noexcept {
  if (this != &other) {
    close();
    master_ = std::exchange(other.master_, -1);
    slave_ = std::exchange(other.slave_, -1);
    path_ = std::move(other.path_);
  }
  return *this;
}

PseudoTerminal::~PseudoTerminal() {
  close();
}

void PseudoTerminal::close() {
  for (int* fd : {&master_, &slave_}) {
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
  }
}

void PseudoTerminal::closeMaster() {
  if (master_ >= 0) {
    ::close(master_);
    master_ = -1;
  }
}

bool writeAll(int fd, std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      return false;  // closed, failed, or full because nobody reads: dropped, as a UART would
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace reachstim::serial
