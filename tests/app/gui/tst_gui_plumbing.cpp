// The lock-free plumbing between the GUI and the tick: the LatestValue triple buffer never hands out a torn
// or older value, the SessionLoop's hand-over gives every activity its own clock from 0 and returns the
// previous one exactly once, and the header's device health follows what the activity published.
#include "app/gui/device_status.h"
#include "app/gui/latest_value.h"
#include "app/gui/session_loop.h"
#include "app/gui/supervised_activity.h"

#include <QtTest>

#include <thread>

using namespace reachstim;
using namespace reachstim::gui;

namespace {

struct Pair {
  std::uint64_t a = 0;
  std::uint64_t b = 0;
  std::array<std::uint64_t, 32> padding{};  // big enough that a torn copy would show
};

SafetyLimits wideLimits() {
  SafetyLimits limits;
  limits.angle_min = {-1.0, -2.0, -1.0};
  limits.angle_max = {3.0, 2.0, 3.0};
  limits.max_charge_uC.fill(10.0);
  return limits;
}

}  // namespace

class TstGuiPlumbing : public QObject {
  Q_OBJECT
 private slots:
  void latestValueIsNeverTornOrOlder() {
    LatestValue<Pair> box;
    constexpr std::uint64_t kCount = 200000;
    std::thread writer([&] {
      for (std::uint64_t i = 1; i <= kCount; ++i) {
        Pair p;
        p.a = p.b = i;
        p.padding.fill(i);
        box.publish(p);
      }
    });
    std::uint64_t last = 0;
    Pair p;
    while (last < kCount) {
      if (box.take(&p)) {
        QVERIFY(p.a == p.b && p.padding.back() == p.a);
        QVERIFY(p.a > last);  // every take is newer than the one before
        last = p.a;
      }
    }
    writer.join();
    QVERIFY(!box.take(&p));  // nothing new since the last value
  }

  void handOverGivesEachActivityItsOwnClock() {
    auto patient = sim::VirtualPatient::create(*sim::subjectPreset("S1"));
    QVERIFY(patient.ok());
    EmergencyStop stop;
    SessionLoop loop(**patient, true);
    HoldActivity first(**patient, stop, wideLimits());
    HoldActivity second(**patient, stop, wideLimits());
    QVERIFY(loop.submit(&first));
    QVERIFY(!loop.submit(&second));  // the slot is taken until a tick empties it
    const auto tickAt = [&](std::uint64_t i) {
      TickContext c;
      c.index = i;
      c.now_s = c.scheduled_s = static_cast<double>(i) * kSamplePeriod;
      loop.tick(c);
    };
    for (std::uint64_t i = 0; i < 5; ++i) {
      tickAt(i);
    }
    QCOMPARE(first.ticksStarted(), std::uint64_t(5));
    QVERIFY(loop.collectRetired() == nullptr);
    QVERIFY(loop.submit(&second));
    tickAt(5);
    tickAt(6);
    QVERIFY(!loop.submit(&first));  // the retired one is not collected yet
    QCOMPARE(loop.collectRetired(), static_cast<Activity*>(&first));
    QVERIFY(loop.collectRetired() == nullptr);         // exactly once
    QCOMPARE(first.ticksStarted(), std::uint64_t(5));  // never ticked again
    QCOMPARE(second.ticksStarted(), std::uint64_t(2));
    TelemetryRecord records[8];
    QCOMPARE(second.drainTelemetry(records, 8), std::size_t(2));
    QCOMPARE(records[0].time_s, 0.0);  // its own clock
    QCOMPARE(records[1].time_s, kSamplePeriod);
  }

  void deviceHealthFollowsTheActivity() {
    DeviceHealth idle = deriveHealth(true, nullptr, false);
    QCOMPARE(idle.state[DeviceHealth::Patient], Health::Ok);
    QCOMPARE(idle.state[DeviceHealth::Stimulator], Health::Idle);
    QCOMPARE(idle.state[DeviceHealth::Gaze], Health::NotConnected);

    ActivityLog log;
    TelemetryRecord r;
    r.tracker_valid = false;
    log.telemetry.assign(20, r);
    log.hasStatus = true;
    log.status.kind = ActivityKind::Thresholds;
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

QTEST_GUILESS_MAIN(TstGuiPlumbing)
#include "tst_gui_plumbing.moc"
