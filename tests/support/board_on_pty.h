#pragma once
// The exoskeleton board's side (exoboard::BoardFdRunner) served on the master of a pseudo-terminal, for the
// tests and benchmarks that open ExoBoardHost on path() as they would open /dev/ttyACM0. The slave stays
// open with the object, so the board never sees a hang-up while the host reopens the line.
//
// Threads: the runner's own thread serves the line; the rest from the owner's thread.

#include "devices/exo_board/exoboard_board.h"
#include "devices/serial/pseudo_terminal.h"

#include <memory>
#include <string>

namespace reachstim::support {

class BoardOnPty {
 public:
  // Opens the pty and starts the board on it; ok() says whether that worked. `hardware` outlives this.
  explicit BoardOnPty(exoboard::BoardHardware& hardware);
  ~BoardOnPty();
  BoardOnPty(const BoardOnPty&) = delete;
  BoardOnPty& operator=(const BoardOnPty&) = delete;

  bool ok() const { return runner_ != nullptr; }
  const std::string& path() const { return pty_.path(); }  // the slave device, for the host
  // The cable is pulled: the board stops and the master closes (the host reads end of file).
  void pull();

 private:
  serial::PseudoTerminal pty_;
  std::unique_ptr<exoboard::BoardFdRunner> runner_;
};

}  // namespace reachstim::support
