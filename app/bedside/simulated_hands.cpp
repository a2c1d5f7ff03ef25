#include "app/bedside/simulated_hands.h"

namespace reachstim::bedside {

void SimulatedHands::place(const JointArray& pose, bool letGo, double now_s) {
  if (guide_ == nullptr) {
    return;
  }
  guide_->guideTo(pose, kSpeed_rad_s);
  state_ = HandsState::Guiding;
  letGo_ = letGo;
  timedOut_ = false;
  since_s_ = now_s;
}

void SimulatedHands::lockAndLetGo(double now_s) {
  if (guide_ == nullptr) {
    return;
  }
  state_ = HandsState::Locking;
  since_s_ = now_s;
}

bool SimulatedHands::step(double now_s, ActuatorCommand& command) {
  switch (state_) {
    case HandsState::Off:
    case HandsState::Holding:
      return false;
    case HandsState::Guiding: {
      const bool settled = guide_->guideSettled();
      timedOut_ = !settled && now_s - since_s_ > kTimeout_s;
      if (settled || timedOut_) {
        state_ = letGo_ ? HandsState::Locking : HandsState::Holding;
        since_s_ = now_s;
      }
      command = ActuatorCommand::safe();
      command.brakes_lock = {state_ != HandsState::Guiding && letGo_, state_ != HandsState::Guiding && letGo_,
                             state_ != HandsState::Guiding && letGo_};
      return true;
    }
    case HandsState::Locking:
      command = ActuatorCommand::safe();
      if (now_s - since_s_ >= kLockSeconds - 1e-9) {
        guide_->releaseGuide();
        state_ = HandsState::Off;
      }
      return true;
  }
  return false;
}

}  // namespace reachstim::bedside
