#pragma once
// The clinician's main window: patient and session on top, device status, the emergency stop, and
// the session's steps. Wiring only; the work happens in the engine and the devices.

#include <QMainWindow>

class QLabel;

namespace reachstim {

class EmergencyStopButton;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

 private:
  void onEmergencyStop();

  EmergencyStopButton* emergencyStop_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace reachstim
