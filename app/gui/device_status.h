#pragma once
// The devices as the header shows them: the virtual patient (when the bundle simulates one), the
// stimulator, the exoskeleton and the tracker, each with what it is, its port and its state (idle,
// connected, fault, lost, with why), and the gaze screen; derived from the devices' own reports
// (bedside::DeviceReport, polled by the main window) and what the current activity published, and the
// row of indicators that shows it with the safe-state line below.
//
// Threading: GUI thread only.

#include "app/bedside/activity.h"
#include "app/bedside/device_report.h"

#include <QWidget>

#include <array>

namespace reachstim {
class ElidedLabel;
}

namespace reachstim::gui {

enum class Health { Idle, Ok, Fault, Lost, NotConnected };

struct DeviceHealth {
  enum Device { Patient, Stimulator, Exoskeleton, Tracker, Gaze, kCount };
  std::array<Health, kCount> state{Health::Idle, Health::Idle, Health::Idle, Health::Idle,
                                   Health::NotConnected};
  std::array<QString, kCount> source;  // what it is and its port ("RehaStim 1 (/dev/ttyUSB0)"), "" unknown
  std::array<QString, kCount> why;     // why it is not Ok, when it is not
  bool simulated = true;               // the bundle simulates a patient (the Patient entry is shown)
  bool latched = false;                // the safety supervisor holds the safe state
  QString fault;                       // its reason, when known
};

struct DeviceInputs {
  bool backendOk = true;  // the controller could use the devices at all
  bool simulated = true;  // the bundle has a simulation clock (a virtual patient)
  // The newest report of each device, by bedside::DeviceRole (a default report: nothing known beyond the
  // readings).
  std::array<bedside::DeviceReport, bedside::kDeviceRoles> reports{};
  const bedside::ActivityLog* log = nullptr;  // the current activity's (null when nothing runs yet)
  bool gazeScreenOpen = false;
};

// GUI thread.
DeviceHealth deriveHealth(const DeviceInputs& inputs);
// GUI thread. The reports of `reporters` now (a default report for a device without one). Takes each
// device's lock briefly: call it a few times a second, not per record.
std::array<bedside::DeviceReport, bedside::kDeviceRoles> pollReports(
    const bedside::DeviceReporters& reporters);

class DeviceStatusPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit DeviceStatusPanel(QWidget* parent = nullptr);
  // GUI thread.
  void show(const DeviceHealth& health);
  const DeviceHealth& health() const { return health_; }
  // GUI thread. The device's name as the header shows it ("Stimulator").
  static QString deviceName(int device);
  // GUI thread. The safe-state line as shown ("" while nothing is wrong).
  QString safetyText() const;

 private:
  DeviceHealth health_;
  std::array<ElidedLabel*, DeviceHealth::kCount> labels_{};
  ElidedLabel* safety_ = nullptr;
};

}  // namespace reachstim::gui
