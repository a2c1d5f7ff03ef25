#include "app/gui/device_status.h"

#include "widgets/indicators/elided_label.h"

#include <QHBoxLayout>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace reachstim::gui {

namespace {

QString deviceName(int device) {
  switch (device) {
    case DeviceHealth::Patient:
      return DeviceStatusPanel::tr("Virtual patient");
    case DeviceHealth::Stimulator:
      return DeviceStatusPanel::tr("Stimulator");
    case DeviceHealth::Exoskeleton:
      return DeviceStatusPanel::tr("Exoskeleton");
    case DeviceHealth::Tracker:
      return DeviceStatusPanel::tr("Tracker");
    case DeviceHealth::Gaze:
      return DeviceStatusPanel::tr("Gaze");
  }
  return {};
}

QString stateName(Health h) {
  switch (h) {
    case Health::Idle:
      return DeviceStatusPanel::tr("idle");
    case Health::Ok:
      return DeviceStatusPanel::tr("connected");
    case Health::Fault:
      return DeviceStatusPanel::tr("fault");
    case Health::NotConnected:
      return DeviceStatusPanel::tr("not connected");
  }
  return {};
}

QString colour(Health h) {
  switch (h) {
    case Health::Ok:
      return "#2e7d32";
    case Health::Fault:
      return "#c62828";
    case Health::Idle:
    case Health::NotConnected:
      return "#757575";
  }
  return "#757575";
}

// Below the helpers on purpose: lupdate 6.4 loses the namespace of the tr() calls that follow a
// `constexpr std::size_t` line, and files their texts under the wrong context.
constexpr std::size_t kTrackerWindow = 10;  // 0.4 s: longer than the tracker's usual dropouts

}  // namespace

DeviceHealth deriveHealth(bool patientCreated, const bedside::ActivityLog* log, bool gazeScreenOpen) {
  DeviceHealth h;
  h.state[DeviceHealth::Patient] = patientCreated ? Health::Ok : Health::Fault;
  h.state[DeviceHealth::Gaze] = gazeScreenOpen ? Health::Ok : Health::NotConnected;
  if (!patientCreated || !log || log->telemetry.empty()) {
    return h;
  }
  const TelemetryRecord& last = log->telemetry.back();
  const bool anglesOk =
      std::all_of(last.angles.begin(), last.angles.end(), [](double a) { return std::isfinite(a); }) &&
      (!log->hasStatus || log->status.kind == bedside::ActivityKind::Trial || log->status.angles_valid);
  h.state[DeviceHealth::Exoskeleton] = anglesOk ? Health::Ok : Health::Fault;
  h.state[DeviceHealth::Stimulator] =
      !log->hasStatus || log->status.stimulator_ack ? Health::Ok : Health::Fault;
  const std::size_t n = std::min(kTrackerWindow, log->telemetry.size());
  const bool seen = std::any_of(log->telemetry.end() - static_cast<std::ptrdiff_t>(n), log->telemetry.end(),
                                [](const TelemetryRecord& r) { return r.tracker_valid; });
  h.state[DeviceHealth::Tracker] = seen ? Health::Ok : Health::Fault;
  if (log->hasStatus) {
    h.latched = log->status.latched;
    h.fault = QString::fromUtf8(log->status.fault.data());
  }
  return h;
}

DeviceStatusPanel::DeviceStatusPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("deviceStatus");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  for (int d = 0; d < DeviceHealth::kCount; ++d) {
    labels_[static_cast<std::size_t>(d)] = new ElidedLabel(Qt::ElideRight, this);
    labels_[static_cast<std::size_t>(d)]->setObjectName(QString("device%1").arg(d));
    row->addWidget(labels_[static_cast<std::size_t>(d)]);
  }
  row->addStretch();
  layout->addLayout(row);
  // A line of its own, there also while empty: the safe-state message with its reason neither squeezes
  // the devices nor moves the emergency stop when it appears; elided, it cannot widen the window.
  safety_ = new ElidedLabel(Qt::ElideRight, this);
  safety_->setObjectName("safetyState");
  layout->addWidget(safety_);
  show(health_);
}

void DeviceStatusPanel::show(const DeviceHealth& health) {
  health_ = health;
  for (int d = 0; d < DeviceHealth::kCount; ++d) {
    const Health h = health.state[static_cast<std::size_t>(d)];
    labels_[static_cast<std::size_t>(d)]->setText(
        QString("<span style='color:%1'>&#9679;</span> %2: %3").arg(colour(h), deviceName(d), stateName(h)));
  }
  safety_->setText(
      health.latched
          ? tr("<b style='color:#c62828'>SAFE STATE: stimulation off, brakes locked%1</b>")
                .arg(health.fault.isEmpty() ? QString() : " (" + health.fault.toHtmlEscaped() + ")")
          : QString());
}

}  // namespace reachstim::gui
