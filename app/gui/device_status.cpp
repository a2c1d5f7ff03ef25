#include "app/gui/device_status.h"

#include "widgets/indicators/elided_label.h"

#include <QHBoxLayout>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace reachstim::gui {

namespace {

QString stateName(Health h) {
  switch (h) {
    case Health::Idle:
      return DeviceStatusPanel::tr("idle");
    case Health::Ok:
      return DeviceStatusPanel::tr("connected");
    case Health::Fault:
      return DeviceStatusPanel::tr("fault");
    case Health::Lost:
      return DeviceStatusPanel::tr("LOST");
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
    case Health::Lost:
      return "#c62828";
    case Health::Idle:
    case Health::NotConnected:
      return "#757575";
  }
  return "#757575";
}

// A real device by its name and port; the virtual patient's devices are the Patient entry already.
QString sourceOf(const bedside::DeviceReport& report) {
  return report.port.empty() ? QString()
                             : QString("%1 (%2)").arg(QString::fromStdString(report.name),
                                                      QString::fromStdString(report.port));
}

// Below the helpers on purpose: lupdate 6.4 loses the namespace of the tr() calls that follow a
// `constexpr std::size_t` line, and files their texts under the wrong context.
constexpr std::size_t kTrackerWindow = 10;  // 0.4 s: longer than the tracker's usual dropouts

}  // namespace

QString DeviceStatusPanel::deviceName(int device) {
  switch (device) {
    case DeviceHealth::Patient:
      return tr("Virtual patient");
    case DeviceHealth::Stimulator:
      return tr("Stimulator");
    case DeviceHealth::Exoskeleton:
      return tr("Exoskeleton");
    case DeviceHealth::Tracker:
      return tr("Tracker");
    case DeviceHealth::Gaze:
      return tr("Gaze");
  }
  return {};
}

std::array<bedside::DeviceReport, bedside::kDeviceRoles> pollReports(
    const bedside::DeviceReporters& reporters) {
  std::array<bedside::DeviceReport, bedside::kDeviceRoles> reports{};
  for (std::size_t i = 0; i < reporters.size(); ++i) {
    if (reporters[i]) {
      reports[i] = reporters[i]();
    }
  }
  return reports;
}

DeviceHealth deriveHealth(const DeviceInputs& in) {
  DeviceHealth h;
  h.simulated = in.simulated;
  h.state[DeviceHealth::Patient] = !in.simulated  ? Health::NotConnected
                                   : in.backendOk ? Health::Ok
                                                  : Health::Fault;
  h.state[DeviceHealth::Gaze] = in.gazeScreenOpen ? Health::Ok : Health::NotConnected;
  const std::array<int, bedside::kDeviceRoles> entry{DeviceHealth::Stimulator, DeviceHealth::Exoskeleton,
                                                     DeviceHealth::Tracker};
  for (std::size_t role = 0; role < entry.size(); ++role) {
    h.source[static_cast<std::size_t>(entry[role])] = sourceOf(in.reports[role]);
  }
  const bedside::ActivityLog* log = in.log;
  if (in.backendOk && log && !log->telemetry.empty()) {
    const TelemetryRecord& last = log->telemetry.back();
    const bool anglesOk =
        std::all_of(last.angles.begin(), last.angles.end(), [](double a) { return std::isfinite(a); }) &&
        (!log->hasStatus || log->status.kind == bedside::ActivityKind::Trial || log->status.angles_valid);
    const bool acked = !log->hasStatus || log->status.stimulator_ack;
    const std::size_t n = std::min(kTrackerWindow, log->telemetry.size());
    const bool seen = std::any_of(log->telemetry.end() - static_cast<std::ptrdiff_t>(n), log->telemetry.end(),
                                  [](const TelemetryRecord& r) { return r.tracker_valid; });
    h.state[DeviceHealth::Exoskeleton] = anglesOk ? Health::Ok : Health::Fault;
    h.why[DeviceHealth::Exoskeleton] =
        anglesOk ? QString() : DeviceStatusPanel::tr("no valid encoder angles");
    h.state[DeviceHealth::Stimulator] = acked ? Health::Ok : Health::Fault;
    h.why[DeviceHealth::Stimulator] = acked ? QString() : DeviceStatusPanel::tr("not acknowledging");
    h.state[DeviceHealth::Tracker] = seen ? Health::Ok : Health::Fault;
    h.why[DeviceHealth::Tracker] = seen ? QString() : DeviceStatusPanel::tr("hand not seen");
    if (log->hasStatus) {
      h.latched = log->status.latched;
      h.fault = QString::fromUtf8(log->status.fault.data());
    }
  }
  // A device that reports itself gone is lost whatever its last readings said.
  for (std::size_t role = 0; role < entry.size(); ++role) {
    if (!in.reports[role].connected) {
      const auto d = static_cast<std::size_t>(entry[role]);
      h.state[d] = Health::Lost;
      h.why[d] = QString::fromStdString(in.reports[role].detail);
    }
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
  QStringList lost;
  for (int d = 0; d < DeviceHealth::kCount; ++d) {
    const auto i = static_cast<std::size_t>(d);
    const Health h = health.state[i];
    ElidedLabel* label = labels_[i];
    label->setVisible(d != DeviceHealth::Patient || health.simulated);
    QString state = stateName(h);
    if (!health.why[i].isEmpty() && h != Health::Lost) {
      state += " (" + health.why[i].toHtmlEscaped() + ")";
    }
    label->setText(
        health.source[i].isEmpty()
            ? QString("<span style='color:%1'>&#9679;</span> %2: %3").arg(colour(h), deviceName(d), state)
            : QString("<span style='color:%1'>&#9679;</span> %2: %3 — %4")
                  .arg(colour(h), deviceName(d), health.source[i].toHtmlEscaped(), state));
    if (h == Health::Lost) {
      lost << tr("%1 lost: %2").arg(deviceName(d), health.why[i].toHtmlEscaped());
    }
  }
  QString text;
  if (!lost.isEmpty()) {
    text = "<b style='color:#c62828'>" + lost.join("; ") + ".</b> ";
  }
  if (health.latched) {
    text += tr("<b style='color:#c62828'>SAFE STATE: stimulation off, brakes locked%1</b>")
                .arg(health.fault.isEmpty() ? QString() : " (" + health.fault.toHtmlEscaped() + ")");
  }
  safety_->setText(text);
}

QString DeviceStatusPanel::safetyText() const {
  return safety_->text();
}

}  // namespace reachstim::gui
