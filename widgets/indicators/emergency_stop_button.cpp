#include "widgets/indicators/emergency_stop_button.h"

namespace reachstim {

EmergencyStopButton::EmergencyStopButton(QWidget* parent) : QPushButton(parent) {
  setText(tr("EMERGENCY STOP"));
  setToolTip(tr("Stops all stimulation and locks every brake at once (Space or Esc)"));
  setObjectName("emergencyStop");
  setMinimumHeight(64);
  setStyleSheet(
      "QPushButton { background: #c62828; color: white; font-weight: bold; font-size: 18pt;"
      " border-radius: 8px; padding: 8px 24px; }"
      "QPushButton:pressed { background: #8e0000; }");
  connect(this, &QPushButton::clicked, this, &EmergencyStopButton::emergencyStopRequested);
}

}  // namespace reachstim
