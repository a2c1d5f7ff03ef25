// Every sensor fault of the virtual patient, injected while a muscle is being ramped, ends in zero charge
// and every brake locked in the very tick the supervisor latches, through each caller of the one
// SupervisedStep that ramps a muscle at set-up: the headless set-up (HeadlessBedside, what `reachstim-cli
// trial` runs) and the GUI wizard's threshold ramp (ThresholdActivity under the ActivityLoop, the tick side
// of the wizard's threshold page, fed the same commands its buttons post). The trial tick (ArmSystem) is
// tested against the same faults in tst_arm_system_safety.
//
// Allowance (supervisor.h): NaN angles latch in the same tick; invalid or frozen encoders once the frame
// has not advanced for sensor_stale_after_s (0.2 s = 5 ticks, so by the 6th); a stimulator that does not
// acknowledge after max_missed_acks (2) misses, by the 4th tick. Before the one supervised step the GUI
// stamped the frame with its own clock, so frozen encoders were never seen as stale there.
#include "app/backends/simulated_backends.h"
#include "app/bedside/activity_loop.h"
#include "app/bedside/headless_bedside.h"
#include "app/bedside/setup_activities.h"
#include "app/bedside/simulated_setup.h"
#include "engine/setup/threshold_procedure.h"

#include <QtTest>

#include <memory>

using namespace reachstim;

namespace {

constexpr Muscle kRamped = Muscle::Biceps;
constexpr double kStimulating_uC = 1.0;  // the ramp is well under way

std::unique_ptr<sim::VirtualPatient> makePatient() {
  auto subject = sim::subjectPreset("S1");
  auto created = sim::VirtualPatient::create(*subject);
  return created ? std::move(created.value()) : nullptr;
}

sim::FaultInjection faultNamed(const QByteArray& fault) {
  sim::FaultInjection f;
  f.nan_angle[index(Joint::Elbow)] = fault == "nan";
  f.encoders_invalid = fault == "invalid";
  f.freeze_encoders = fault == "freeze";
  f.stimulator_no_ack = fault == "no ack";
  return f;
}

bool allZero(const MuscleArray& charges) {
  for (double c : charges) {
    if (c != 0.0) {
      return false;
    }
  }
  return true;
}

const BrakeArray kAllLocked{true, true, true};

}  // namespace

class TstSetupFaults : public QObject {
  Q_OBJECT

  static void faultTable() {
    QTest::addColumn<QByteArray>("fault");
    QTest::addColumn<int>("allowedTicks");
    QTest::addColumn<QByteArray>("detail");
    QTest::newRow("NaN elbow angle") << QByteArray("nan") << 1 << QByteArray("theta_f angle");
    QTest::newRow("encoders invalid") << QByteArray("invalid") << 6 << QByteArray("stale");
    QTest::newRow("encoders frozen") << QByteArray("freeze") << 6 << QByteArray("stale");
    QTest::newRow("stimulator not acknowledging") << QByteArray("no ack") << 4 << QByteArray("acks");
  }

 private slots:
  void headlessRampStopsInTheLatchingTick_data() { faultTable(); }
  void headlessRampStopsInTheLatchingTick() {
    QFETCH(QByteArray, fault);
    QFETCH(int, allowedTicks);
    QFETCH(QByteArray, detail);
    auto patient = makePatient();
    QVERIFY(patient);
    bedside::HeadlessBedside bench(backends::simulatedBackends(*patient), bedside::setupSafetyLimits(40.0));
    QVERIFY(bench.placeArm(bedside::thresholdPose(kRamped), 0.6));
    setup::ThresholdProcedure procedure;
    procedure.start(kRamped);
    const auto ramp = [&](const SensorFrame& frame) { return procedure.step(frame); };
    for (int i = 0; i < 200 && bench.lastOutput().command.charge_uC[index(kRamped)] < kStimulating_uC; ++i) {
      QVERIFY(bench.tick(ramp));
    }
    QVERIFY(bench.lastOutput().command.charge_uC[index(kRamped)] >= kStimulating_uC);

    patient->setFaults(faultNamed(fault));
    int latchedAfter = -1;
    for (int i = 1; i <= 25 && latchedAfter < 0; ++i) {
      if (!bench.tick(ramp)) {
        latchedAfter = i;
      }
    }
    QVERIFY2(latchedAfter >= 1 && latchedAfter <= allowedTicks,
             qPrintable(QString("latched after %1 ticks (-1: not within 1 s)").arg(latchedAfter)));
    const bedside::SupervisedOutput& out = bench.lastOutput();
    QVERIFY(out.newly_latched);
    QVERIFY(allZero(out.command.charge_uC));  // written in the latching tick itself
    QCOMPARE(out.command.brakes_lock, kAllLocked);
    QVERIFY2(QByteArray(out.event.detail.data()).contains(detail), out.event.detail.data());
    bench.wait(0.2);  // what the muscle actually gets once the stimulator's latency has passed
    QVERIFY(allZero(patient->appliedCharge()));
  }

  void wizardRampStopsInTheLatchingTick_data() { faultTable(); }
  void wizardRampStopsInTheLatchingTick() {
    QFETCH(QByteArray, fault);
    QFETCH(int, allowedTicks);
    QFETCH(QByteArray, detail);
    auto patient = makePatient();
    QVERIFY(patient);
    EmergencyStop stop;
    bedside::ThresholdActivity activity(backends::simulatedBackends(*patient), stop,
                                        bedside::setupSafetyLimits(40.0));
    bedside::ActivityLoop loop(patient.get(), true);
    QVERIFY(loop.submit(&activity));
    std::uint64_t tickIndex = 0;
    TelemetryRecord last;
    bedside::ActivityStatus status;
    const auto tick = [&] {
      TickContext c;
      c.index = tickIndex++;
      c.now_s = c.scheduled_s = static_cast<double>(c.index) * kSamplePeriod;
      loop.tick(c);
      TelemetryRecord records[4];
      const std::size_t n = activity.drainTelemetry(records, 4);
      QCOMPARE(n, std::size_t(1));  // one record per tick
      last = records[0];
      activity.takeStatus(&status);
    };
    // What the threshold page's buttons post: move the arm there (and let go), then start the ramp.
    QVERIFY(activity.post(
        bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1, bedside::thresholdPose(kRamped))));
    tick();
    for (int i = 0; i < 500 && status.hands != bedside::HandsState::Off; ++i) {
      tick();
    }
    QCOMPARE(status.hands, bedside::HandsState::Off);
    QVERIFY(activity.post(bedside::makeCommand(bedside::SetupCommand::StartMuscle, int(index(kRamped)))));
    for (int i = 0; i < 200 && last.charge_uC[index(kRamped)] < kStimulating_uC; ++i) {
      tick();
    }
    QVERIFY(last.charge_uC[index(kRamped)] >= kStimulating_uC);
    QVERIFY(!status.latched);

    patient->setFaults(faultNamed(fault));
    int latchedAfter = -1;
    for (int i = 1; i <= 25 && latchedAfter < 0; ++i) {
      tick();
      if (status.latched) {
        latchedAfter = i;
      }
    }
    QVERIFY2(latchedAfter >= 1 && latchedAfter <= allowedTicks,
             qPrintable(QString("latched after %1 ticks (-1: not within 1 s)").arg(latchedAfter)));
    QVERIFY(allZero(last.charge_uC));  // the record of the latching tick: what it wrote
    QCOMPARE(last.brakes_locked, kAllLocked);
    QVERIFY2(QByteArray(status.fault.data()).contains(detail), status.fault.data());
    Event events[64];
    bool sawFault = false;
    for (std::size_t i = 0, n = activity.drainEvents(events, 64); i < n; ++i) {
      sawFault = sawFault || (events[i].kind == EventKind::SafetyFault &&
                              QByteArray(events[i].detail.data()).contains(detail));
    }
    QVERIFY(sawFault);
    QCOMPARE(status.thresholds.state, int(setup::ThresholdProcedure::State::Stopped));
    for (int i = 0; i < 5; ++i) {
      tick();
    }
    QVERIFY(allZero(patient->appliedCharge()));
  }
};

QTEST_GUILESS_MAIN(TstSetupFaults)
#include "tst_setup_faults.moc"
