// The header's device health follows what the current activity published and what each device reports
// of itself: its name and port, and a device that is gone is shown lost with its reason.
#include "app/bedside/activity.h"
#include "app/gui/device_status.h"
#include "widgets/indicators/elided_label.h"

#include <QtTest>

#include <cstdio>

using namespace reachstim;
using namespace reachstim::gui;

class TstDeviceStatus : public QObject {
  Q_OBJECT
 private slots:
  void deviceHealthFollowsTheActivity() {
    DeviceHealth idle = deriveHealth(DeviceInputs{});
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
    DeviceInputs in;
    in.log = &log;
    in.gazeScreenOpen = true;
    const DeviceHealth h = deriveHealth(in);
    QCOMPARE(h.state[DeviceHealth::Exoskeleton], Health::Ok);
    QCOMPARE(h.state[DeviceHealth::Stimulator], Health::Fault);
    QCOMPARE(h.why[DeviceHealth::Stimulator], QString("not acknowledging"));
    QCOMPARE(h.state[DeviceHealth::Tracker], Health::Fault);  // no hand seen for 0.4 s
    QCOMPARE(h.state[DeviceHealth::Gaze], Health::Ok);
    QVERIFY(h.latched);
    QVERIFY(h.fault.contains("acknowledging"));
    log.telemetry.back().tracker_valid = true;
    in.gazeScreenOpen = false;
    QCOMPARE(deriveHealth(in).state[DeviceHealth::Tracker], Health::Ok);
  }

  void eachRealDeviceShowsItsPortAndALossItsReason() {
    bedside::ActivityLog log;
    log.telemetry.assign(5, TelemetryRecord{});
    log.hasStatus = true;
    log.status.angles_valid = true;
    DeviceInputs in;
    in.simulated = false;
    in.log = &log;
    in.reports[0] = {"RehaStim 1", "/dev/ttyUSB0", true, "RehaStim 1 on /dev/ttyUSB0"};
    in.reports[1] = {"exoskeleton board", "/dev/ttyACM0", false,
                     "exoskeleton board on /dev/ttyACM0: disconnected: the port vanished"};
    const DeviceHealth h = deriveHealth(in);
    QCOMPARE(h.state[DeviceHealth::Patient], Health::NotConnected);
    QCOMPARE(h.state[DeviceHealth::Stimulator], Health::Ok);
    QCOMPARE(h.source[DeviceHealth::Stimulator], QString("RehaStim 1 (/dev/ttyUSB0)"));
    QCOMPARE(h.state[DeviceHealth::Exoskeleton], Health::Lost);  // whatever its last reading said
    QVERIFY(h.why[DeviceHealth::Exoskeleton].contains("vanished"));
    QVERIFY(h.source[DeviceHealth::Tracker].isEmpty());  // no port: nothing to name

    DeviceStatusPanel panel;
    panel.show(h);
    const auto* stimulator = panel.findChild<ElidedLabel*>(QString("device%1").arg(DeviceHealth::Stimulator));
    QVERIFY2(
        stimulator->text().contains("RehaStim 1 (/dev/ttyUSB0)") && stimulator->text().contains("connected"),
        qPrintable(stimulator->text()));
    QVERIFY(panel.findChild<ElidedLabel*>("device0")->isHidden());  // no virtual patient
    QVERIFY2(panel.safetyText().contains("Exoskeleton lost: exoskeleton board on /dev/ttyACM0"),
             qPrintable(panel.safetyText()));
  }
};

QTEST_MAIN(TstDeviceStatus)
#include "tst_device_status.moc"
