#include "engine/setup/teach_recording.h"

namespace reachstim::setup {

void TeachRecording::start() {
  averager_.restart();
  holding_.start();
  state_ = State::Recording;
}

TeachRecording::State TeachRecording::step(const SensorFrame& frame) {
  if (state_ != State::Recording) {
    return state_;
  }
  averager_.add(frame);
  const HoldingCheck::State held = holding_.step(frame);
  if (held == HoldingCheck::State::Slid) {
    state_ = State::Slid;
  } else if (averager_.complete() && held == HoldingCheck::State::Held) {
    state_ = State::Taught;
  }
  return state_;
}

}  // namespace reachstim::setup
