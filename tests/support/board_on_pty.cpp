#include "tests/support/board_on_pty.h"

namespace reachstim::support {

BoardOnPty::BoardOnPty(exoboard::BoardHardware& hardware) {
  auto pty = serial::PseudoTerminal::open();
  if (!pty) {
    return;  // ok() says so
  }
  pty_ = std::move(pty.value());
  runner_ = std::make_unique<exoboard::BoardFdRunner>(pty_.master(), hardware);
  runner_->start();
}

BoardOnPty::~BoardOnPty() {
  if (runner_) {
    runner_->stop();
  }
}

void BoardOnPty::pull() {
  if (runner_) {
    runner_->stop();
  }
  pty_.closeMaster();
}

}  // namespace reachstim::support
