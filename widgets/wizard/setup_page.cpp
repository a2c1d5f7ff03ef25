#include "widgets/wizard/setup_page.h"

namespace reachstim::wizard {

void SetupPage::setStimulating(bool stimulating) {
  if (stimulating != stimulating_) {
    stimulating_ = stimulating;
    emit completeChanged();
  }
}

void SetupPage::setSimulatedHands(bool available) {
  if (available != simulatedHands_) {
    simulatedHands_ = available;
    simulatedHandsChanged();
  }
}

bool SetupPage::validatePage() {
  if (!isComplete()) {
    return false;
  }
  emit acceptRequested();
  return true;
}

}  // namespace reachstim::wizard
