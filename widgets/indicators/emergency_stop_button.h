#pragma once
// The big red emergency stop. It only emits the intent; whoever owns the real-time loop acts on it.

#include <QPushButton>

namespace reachstim {

class EmergencyStopButton : public QPushButton {
  Q_OBJECT
 public:
  explicit EmergencyStopButton(QWidget* parent = nullptr);

 signals:
  // Emitted on click; GUI thread.
  void emergencyStopRequested();
};

}  // namespace reachstim
