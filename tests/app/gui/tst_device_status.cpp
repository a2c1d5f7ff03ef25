// The header's device health follows what the current activity published.
#include "app/bedside/activity.h"
#include "app/gui/device_status.h"

#include <QtTest>

#include <cstdio>

using namespace reachstim;
using namespace reachstim::gui;

class TstDeviceStatus : public QObject {
  Q_OBJECT
 private slots:
  void deviceHealthFollowsTheActivity() {
    DeviceHealth idle = deriveHealth(true, nullptr, false);
    QCOMPARE(idle.state[DeviceHealth::Patient], Health::Ok);
    QCOMPARE(idle.state[DeviceHealth::Stimulator], Health::Idle);
    QCOMPARE(idle.state[DeviceHealth::Gaze], Health::NotConnected);

    bedside::ActivityLog log;
    TelemetryRecord r;
    r.tracker_valid = false;
    log.telemetry.assign(20, r);
    log.hasStatus = true;
    log.status.kind = bedside::ActivityKind::Thresholds;
    log.status.angles_valid = true;
    log.status.stimulator_ack = false;
    log.status.latched = true;
    std::snprintf(log.status.fault.data(), log.status.fault.size(), "stimulator not acknowledging");
    const DeviceHealth h = deriveHealth(true, &log, true);
    QCOMPARE(h.state[DeviceHealth::Exoskeleton], Health::Ok);
    QCOMPARE(h.state[DeviceHealth::Stimulator], Health::Fault);
    QCOMPARE(h.state[DeviceHealth::Tracker], Health::Fault);  // no hand seen for 0.4 s
    QCOMPARE(h.state[DeviceHealth::Gaze], Health::Ok);
    QVERIFY(h.latched);
    QVERIFY(h.fault.contains("acknowledging"));
    log.telemetry.back().tracker_valid = true;
    QCOMPARE(deriveHealth(true, &log, false).state[DeviceHealth::Tracker], Health::Ok);
  }
};

QTEST_GUILESS_MAIN(TstDeviceStatus)
#include "tst_device_status.moc"
