// The ActivityLoop's lock-free hand-over gives every activity its own clock from 0 and returns the previous
// one exactly once.
#include "app/backends/simulated_backends.h"
#include "app/bedside/activity_loop.h"
#include "app/bedside/supervised_activity.h"

#include <QtTest>

using namespace reachstim;

namespace {

SafetyLimits wideLimits() {
  SafetyLimits limits;
  limits.angle_min = {-1.0, -2.0, -1.0};
  limits.angle_max = {3.0, 2.0, 3.0};
  limits.max_charge_uC.fill(10.0);
  return limits;
}

}  // namespace

class TstActivityLoop : public QObject {
  Q_OBJECT
 private slots:
  void handOverGivesEachActivityItsOwnClock() {
    auto patient = sim::VirtualPatient::create(*sim::subjectPreset("S1"));
    QVERIFY(patient.ok());
    EmergencyStop stop;
    bedside::ActivityLoop loop(&**patient, true);
    bedside::HoldActivity first(backends::simulatedBackends(**patient), stop, wideLimits());
    bedside::HoldActivity second(backends::simulatedBackends(**patient), stop, wideLimits());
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
    QCOMPARE(loop.collectRetired(), static_cast<bedside::Activity*>(&first));
    QVERIFY(loop.collectRetired() == nullptr);         // exactly once
    QCOMPARE(first.ticksStarted(), std::uint64_t(5));  // never ticked again
    QCOMPARE(second.ticksStarted(), std::uint64_t(2));
    TelemetryRecord records[8];
    QCOMPARE(second.drainTelemetry(records, 8), std::size_t(2));
    QCOMPARE(records[0].time_s, 0.0);  // its own clock
    QCOMPARE(records[1].time_s, kSamplePeriod);
  }
};

QTEST_GUILESS_MAIN(TstActivityLoop)
#include "tst_activity_loop.moc"
