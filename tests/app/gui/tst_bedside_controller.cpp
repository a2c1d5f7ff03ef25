// The session controller on the virtual patient: activities reach the tick through the hand-over slot,
// telemetry comes back one record per tick, and the emergency stop reaches the tick within one 40 ms tick:
// every tick that starts after the press sends zero charge with all brakes locked, in real time (the
// RealtimeRunner at 25 Hz) and in the fast mode. A therapist reset is needed to leave the safe state.
#include "app/bedside/setup_activities.h"
#include "app/gui/bedside_controller.h"
#include "tests/support/simulated_bedside.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::gui;

namespace {

SafetyLimits searchLimits() {
  SafetyLimits limits;
  limits.angle_min = {-0.2, -1.3, -0.2};
  limits.angle_max = {2.2, 1.7, 2.7};
  limits.max_charge_uC.fill(40.0);
  return limits;
}

bool safe(const TelemetryRecord& r) {
  for (double q : r.charge_uC) {
    if (q != 0.0) {
      return false;
    }
  }
  return r.brakes_locked[0] && r.brakes_locked[1] && r.brakes_locked[2];
}

}  // namespace

class TstBedsideController : public QObject {
  Q_OBJECT

  // Ramps the medial deltoid, presses the stop once the charge passes `pressAt_uC`, and checks the records.
  void stopDuringRamp(settings::RunMode mode, double pressAt_uC) {
    BedsideOptions options;
    options.mode = mode;
    options.fast_factor = 10.0;
    BedsideController controller(support::simulatedFor(options), options);
    QVERIFY2(controller.ok(), qPrintable(controller.error()));
    auto activity = std::make_shared<bedside::ThresholdActivity>(
        controller.backends(), controller.emergencyStopFlag(), searchLimits());
    controller.start(activity);
    QVERIFY(controller.running());
    QVERIFY(activity->post(bedside::makeCommand(bedside::SetupCommand::StartMuscle,
                                                static_cast<int>(index(Muscle::DeltoidMedial)))));
    QVERIFY(QTest::qWaitFor(
        [&] { return activity->log().hasStatus && activity->log().status.thresholds.charge_uC > pressAt_uC; },
        20000));

    const std::uint64_t pressed = controller.emergencyStop(EStopSource::Button);
    QVERIFY(QTest::qWaitFor([&] { return activity->log().telemetry.size() > pressed + 3; }, 5000));
    const auto& records = activity->log().telemetry;
    QCOMPARE(activity->telemetryDropped(), std::uint64_t(0));
    QVERIFY(pressed >= 1);
    QVERIFY2(records[pressed - 1].charge_uC[index(Muscle::DeltoidMedial)] > 0.0,
             "the tick before the press was stimulating");
    for (std::size_t i = pressed; i < records.size(); ++i) {
      QVERIFY2(safe(records[i]), qPrintable(QString("record %1 after the press at %2").arg(i).arg(pressed)));
    }
    QVERIFY(QTest::qWaitFor([&] { return activity->log().status.latched; }, 2000));
    // Commands are refused while latched; the therapist's reset leaves the safe state.
    activity->post(
        bedside::makeCommand(bedside::SetupCommand::StartMuscle, static_cast<int>(index(Muscle::Biceps))));
    QTest::qWait(200);
    QVERIFY(safe(activity->log().telemetry.back()));
    controller.therapistReset();
    QVERIFY(QTest::qWaitFor([&] { return !activity->log().status.latched; }, 2000));
    QVERIFY(!controller.emergencyStopRaised());
  }

 private slots:
  void emergencyStopWithinOneTickInRealTime() { stopDuringRamp(settings::RunMode::RealTime, 0.3); }
  void emergencyStopWithinOneTickInFastMode() { stopDuringRamp(settings::RunMode::Fast, 3.0); }

  void activitiesSwitchWithoutLosingRecords() {
    BedsideOptions options;
    options.mode = settings::RunMode::Fast;
    options.fast_factor = 0.0;
    BedsideController controller(support::simulatedFor(options), options);
    QVERIFY(controller.ok());
    auto hold = std::make_shared<bedside::HoldActivity>(controller.backends(), controller.emergencyStopFlag(),
                                                        searchLimits());
    controller.start(hold);
    QVERIFY(QTest::qWaitFor([&] { return hold->log().telemetry.size() > 10; }, 5000));
    auto teach = std::make_shared<bedside::TeachActivity>(controller.backends(),
                                                          controller.emergencyStopFlag(), searchLimits());
    controller.start(teach);
    QCOMPARE(controller.current().get(), static_cast<bedside::Activity*>(teach.get()));
    QVERIFY(teach->post(bedside::makeCommand(bedside::SetupCommand::Teach, bedside::kTeachRest)));
    QVERIFY(QTest::qWaitFor([&] { return teach->log().status.teach.taught[bedside::kTeachRest]; }, 10000));
    // Each activity's clock starts at 0 and its records are consecutive ticks.
    const auto& records = teach->log().telemetry;
    QCOMPARE(records.front().time_s, 0.0);
    for (std::size_t i = 1; i < records.size(); ++i) {
      QCOMPARE(records[i].time_s, static_cast<double>(i) * kSamplePeriod);
    }
    // The hold ran at real-time pace, the teach-in as fast as possible.
    QVERIFY(hold->log().telemetry.size() < 200);
  }
};

QTEST_MAIN(TstBedsideController)
#include "tst_bedside_controller.moc"
