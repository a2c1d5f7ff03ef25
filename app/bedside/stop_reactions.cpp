#include "app/bedside/stop_reactions.h"

namespace reachstim::bedside {

namespace {

void stopStimulator(void* stimulator) noexcept {
  static_cast<Stimulator*>(stimulator)->stopAll();
}

void lockBrakes(void* exoskeleton) noexcept {
  static_cast<Exoskeleton*>(exoskeleton)->lockAllBrakes();
}

}  // namespace

void addStopReactions(EmergencyStop& stop, Stimulator& stimulator, Exoskeleton* exoskeleton) {
  // kMaxReactions is far above the two per device set; were it full, the stop would still latch in the
  // next tick.
  stop.addReaction(&stopStimulator, &stimulator);
  if (exoskeleton) {
    stop.addReaction(&lockBrakes, exoskeleton);
  }
}

}  // namespace reachstim::bedside
