#pragma once
// The backends' health as the header shows it (virtual patient, stimulator, exoskeleton, tracker, gaze),
// derived from what the current activity published, and the row of indicators that shows it.
//
// Threading: GUI thread only.

#include "app/bedside/activity.h"

#include <QWidget>

#include <array>

namespace reachstim {
class ElidedLabel;
}

namespace reachstim::gui {

enum class Health { Idle, Ok, Fault, NotConnected };

struct DeviceHealth {
  enum Device { Patient, Stimulator, Exoskeleton, Tracker, Gaze, kCount };
  std::array<Health, kCount> state{Health::Idle, Health::Idle, Health::Idle, Health::Idle,
                                   Health::NotConnected};
  bool latched = false;  // the safety supervisor holds the safe state
  QString fault;         // its reason, when known
};

// GUI thread. `log`: the current activity's log (null when nothing runs yet).
DeviceHealth deriveHealth(bool patientCreated, const bedside::ActivityLog* log, bool gazeScreenOpen);

class DeviceStatusPanel : public QWidget {
  Q_OBJECT
 public:
  // GUI thread.
  explicit DeviceStatusPanel(QWidget* parent = nullptr);
  // GUI thread.
  void show(const DeviceHealth& health);
  const DeviceHealth& health() const { return health_; }

 private:
  DeviceHealth health_;
  std::array<ElidedLabel*, DeviceHealth::kCount> labels_{};
  ElidedLabel* safety_ = nullptr;
};

}  // namespace reachstim::gui
