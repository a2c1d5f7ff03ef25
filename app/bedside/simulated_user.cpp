#include "app/bedside/simulated_user.h"

namespace reachstim::bedside {

void SimulatedUser::afterTick(ArmSystem& system, double now_s, bool paused) {
  const tasks::Question q = system.question();
  if (q != asked_) {
    asked_ = q;
    askedAt_s_ = now_s;
    return;
  }
  if (paused) {
    return;
  }
  const double waited = now_s - askedAt_s_;
  bool posted = false;
  switch (q) {
    case tasks::Question::Start:
      posted = waited >= timing_.answer_dwell_s && system.post(TaskCommand::Start);
      break;
    case tasks::Question::ConfirmCancel:
    case tasks::Question::GoStop:
      posted = waited >= timing_.answer_dwell_s && system.post(TaskCommand::AnswerGo);
      break;
    case tasks::Question::HandAction:
      posted = waited >= timing_.hand_action_s && system.post(TaskCommand::HandActionDone);
      break;
    case tasks::Question::None:
      break;
  }
  if (posted) {
    asked_ = tasks::Question::None;  // the next question, even of the same kind, is timed afresh
  }
}

}  // namespace reachstim::bedside
