#pragma once
// A raw pseudo-terminal pair, the serial line of a device that is a program: the emulator's devices and
// the tests' fake devices serve the master side, and the backends open the slave's path as they would
// open /dev/ttyUSB0. The master is non-blocking. Both ends close with the object. Plain POSIX, no Qt.
//
// Threads: any; one owner.

#include "engine/common/result.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace reachstim::serial {

class PseudoTerminal {
 public:
  // A pair opened raw (no echo, no line editing: 8 bits through); the error says why not.
  static Result<PseudoTerminal> open();
  PseudoTerminal() = default;
  PseudoTerminal(PseudoTerminal&& other) noexcept;
  PseudoTerminal& operator=(PseudoTerminal&& other) noexcept;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal();

  bool isOpen() const { return master_ >= 0; }
  int master() const { return master_; }
  int slave() const { return slave_; }
  const std::string& path() const { return path_; }  // the slave device, e.g. /dev/pts/3
  void close();
  // The device unplugged: the line hangs up for whoever has the slave open (reads give end of file).
  void closeMaster();

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
};

// Writes `bytes` to the non-blocking `fd`; false (and the rest dropped) when the line is closed, fails
// or is full because nobody reads it.
bool writeAll(int fd, std::span<const std::uint8_t> bytes);
inline bool writeAll(int fd, const std::vector<std::uint8_t>& bytes) {
  return writeAll(fd, std::span<const std::uint8_t>(bytes));
}

}  // namespace reachstim::serial
