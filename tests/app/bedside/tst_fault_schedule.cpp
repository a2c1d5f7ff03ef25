// The one parser of `--fault KIND@T` and the schedule the trial loop applies: every kind and joint is
// read as written, anything else is refused with a message naming the problem, and each fault is injected
// once, at the first tick whose time is >= T.
#include "app/bedside/fault_schedule.h"
#include "app/bedside/live_fault_drill.h"

#include <QtTest>

#include <vector>

using namespace reachstim;
using namespace reachstim::bedside;

namespace {

class RecordingDrill final : public FaultDrill {
 public:
  void inject(const FaultSpec& spec) override { injected.push_back(spec); }
  void clearFaults() override { ++cleared; }
  std::vector<FaultSpec> injected;
  int cleared = 0;
};

}  // namespace

class TstFaultSchedule : public QObject {
  Q_OBJECT

 private slots:
  void parsesEveryKind_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("torque");
    QTest::addColumn<double>("time");
    const auto row = [](const char* text, FaultKind kind, Joint joint, double torque, double time) {
      QTest::newRow(text) << QString(text) << int(kind) << int(joint) << torque << time;
    };
    const Joint u = Joint::ShoulderElevation, p = Joint::ShoulderRotation, f = Joint::Elbow;
    row("estop@12.5", FaultKind::EStop, u, 0.0, 12.5);
    row("encoder_freeze@0", FaultKind::EncoderFreeze, u, 0.0, 0.0);
    row("encoder_nan@3", FaultKind::EncoderNan, u, 0.0, 3.0);
    row("encoder_nan:theta_f@3", FaultKind::EncoderNan, f, 0.0, 3.0);
    row("encoder_jump:phi_u@4.04", FaultKind::EncoderJump, p, 0.0, 4.04);
    row("stim_no_ack@7", FaultKind::StimNoAck, u, 0.0, 7.0);
    row("stim_unplugged@8", FaultKind::StimUnplugged, u, 0.0, 8.0);
    row("brake_open:theta_f@9", FaultKind::BrakeOpen, f, 0.0, 9.0);
    row("extra_load:phi_u:-2.5@10", FaultKind::ExtraLoad, p, -2.5, 10.0);
    row("tracker_lost@11", FaultKind::TrackerLost, u, 0.0, 11.0);
  }
  void parsesEveryKind() {
    QFETCH(QString, text);
    QFETCH(int, kind);
    QFETCH(int, joint);
    QFETCH(double, torque);
    QFETCH(double, time);
    const auto spec = parseFaultSpec(text.toStdString());
    QVERIFY2(spec, spec ? "" : spec.error().c_str());
    QCOMPARE(int(spec->kind), kind);
    QCOMPARE(int(spec->joint), joint);
    QCOMPARE(spec->torque_Nm, torque);
    QCOMPARE(spec->time_s, time);
  }

  void refusesWhatItCannotRead_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("says");
    QTest::newRow("no time") << "estop"
                             << "must be KIND@T";
    QTest::newRow("empty time") << "estop@"
                                << "not a finite number";
    QTest::newRow("time not a number") << "estop@soon"
                                       << "'soon' is not a finite number";
    QTest::newRow("time with junk") << "estop@3s"
                                    << "'3s' is not a finite number";
    QTest::newRow("negative time") << "estop@-1"
                                   << "must be >= 0";
    QTest::newRow("infinite time") << "estop@inf"
                                   << "not a finite number";
    QTest::newRow("NaN time") << "estop@nan"
                              << "not a finite number";
    QTest::newRow("unknown kind") << "meteor@3"
                                  << "unknown fault 'meteor'";
    QTest::newRow("kind in capitals") << "ESTOP@3"
                                      << "unknown fault 'ESTOP'";
    QTest::newRow("unknown joint") << "brake_open:knee@3"
                                   << "unknown joint 'knee'";
    QTest::newRow("brake without joint") << "brake_open@3"
                                         << "must be brake_open:JOINT@T";
    QTest::newRow("load without torque") << "extra_load:theta_u@3"
                                         << "must be extra_load:JOINT:NM@T";
    QTest::newRow("load torque not a number") << "extra_load:theta_u:heavy@3"
                                              << "'heavy' is not a finite";
    QTest::newRow("estop with a joint") << "estop:theta_u@3"
                                        << "must be estop@T";
    QTest::newRow("nan with two joints") << "encoder_nan:theta_u:phi_u@3"
                                         << "encoder_nan[:JOINT]@T";
  }
  void refusesWhatItCannotRead() {
    QFETCH(QString, text);
    QFETCH(QString, says);
    const auto spec = parseFaultSpec(text.toStdString());
    QVERIFY(!spec);
    QVERIFY2(QString::fromStdString(spec.error()).contains(says), spec.error().c_str());
  }

  void onlyTrackerLossAndExtraLoadAreNotEndangering() {
    for (FaultKind k :
         {FaultKind::EStop, FaultKind::EncoderFreeze, FaultKind::EncoderNan, FaultKind::EncoderJump,
          FaultKind::StimNoAck, FaultKind::StimUnplugged, FaultKind::BrakeOpen}) {
      QVERIFY(endangersUser(k));
    }
    QVERIFY(!endangersUser(FaultKind::TrackerLost));
    QVERIFY(!endangersUser(FaultKind::ExtraLoad));
  }

  void injectsEachFaultOnceAtTheFirstTickAtOrAfterItsTime() {
    RecordingDrill drill;
    EmergencyStop stop;
    FaultSchedule schedule({*parseFaultSpec("tracker_lost@0.1"), *parseFaultSpec("estop@0.08"),
                            *parseFaultSpec("encoder_freeze@0.05")},
                           &drill, stop);
    const auto ticks = [](int n) {
      double t = 0.0;
      for (int i = 0; i < n; ++i) {
        t += kSamplePeriod;  // the tick clock as the runner sums it
      }
      return t;
    };
    schedule.apply(ticks(0));
    schedule.apply(ticks(1));
    QVERIFY(drill.injected.empty());
    QVERIFY(!stop.raised());
    schedule.apply(ticks(2));  // 0.08 >= 0.05 and >= 0.08
    QCOMPARE(drill.injected.size(), std::size_t{1});
    QCOMPARE(int(drill.injected[0].kind), int(FaultKind::EncoderFreeze));
    QVERIFY(stop.raised());
    QCOMPARE(int(stop.firstSource()), int(EStopSource::Button));
    schedule.apply(ticks(3));
    QCOMPARE(drill.injected.size(), std::size_t{2});  // 0.12 >= 0.1
    QCOMPARE(int(drill.injected[1].kind), int(FaultKind::TrackerLost));
    schedule.apply(ticks(4));
    QCOMPARE(drill.injected.size(), std::size_t{2});  // each once
    schedule.clear();
    QCOMPARE(drill.cleared, 1);
  }

  // Every kind's text, read back by the parser, is the same fault (the GUI builds its text this way).
  void faultTextReadsBackAsTheSameFault() {
    QCOMPARE(faultKinds().size(), std::size_t{9});
    for (const char* text : {"estop", "encoder_nan:phi_u", "brake_open:theta_f", "extra_load:theta_u:-2.5",
                             "tracker_lost", "stim_unplugged"}) {
      const auto spec = parseFaultSpec(std::string(text) + "@1");
      QVERIFY2(spec, text);
      QCOMPARE(QString::fromStdString(faultText(*spec)), QString(text));
    }
  }

  // Faults added while the schedule runs keep the time order among those not injected yet, are refused
  // once the reserved room is used (so the tick never allocates), and a clear drops the waiting ones.
  void addedFaultsRunInTimeOrderWithinTheReservedRoom() {
    RecordingDrill drill;
    EmergencyStop stop;
    FaultSchedule schedule({}, &drill, stop, 3);
    QVERIFY(schedule.add(*parseFaultSpec("tracker_lost@0.2")));
    QVERIFY(schedule.add(*parseFaultSpec("encoder_freeze@0.1")));
    QVERIFY(schedule.add(*parseFaultSpec("stim_no_ack@0.3")));
    QVERIFY(!schedule.add(*parseFaultSpec("stim_unplugged@0.4")));  // no room left
    FaultSpec last;
    QCOMPARE(schedule.apply(0.15, &last), std::size_t{1});
    QCOMPARE(int(last.kind), int(FaultKind::EncoderFreeze));
    QCOMPARE(schedule.apply(0.25, &last), std::size_t{1});
    QCOMPARE(int(last.kind), int(FaultKind::TrackerLost));
    schedule.clear();  // stim_no_ack never comes
    QCOMPARE(schedule.apply(1.0), std::size_t{0});
    QCOMPARE(drill.injected.size(), std::size_t{2});
    QVERIFY(schedule.add(*parseFaultSpec("estop@0")));  // the room is free again
  }

  // The GUI's drill: a fault's time is a delay from the tick that takes it; the injected fault and the
  // count come back; a repair clears the devices and drops what waits.
  void liveDrillCountsTheDelayFromTheTickThatTakesIt() {
    RecordingDrill drill;
    EmergencyStop stop;
    LiveFaultDrill live(drill, stop);
    QVERIFY(live.arm(*parseFaultSpec("brake_open:phi_u@0.08")));
    live.apply(10.0);  // taken here: due at 10.08
    live.apply(10.04);
    QVERIFY(drill.injected.empty());
    FaultSpec shown;
    QVERIFY(!live.takeInjected(&shown));
    live.apply(10.08);
    QCOMPARE(drill.injected.size(), std::size_t{1});
    QCOMPARE(int(drill.injected[0].joint), int(Joint::ShoulderRotation));
    QCOMPARE(live.injectedCount(), std::uint64_t{1});
    QVERIFY(live.takeInjected(&shown));
    QCOMPARE(int(shown.kind), int(FaultKind::BrakeOpen));
    QVERIFY(live.arm(*parseFaultSpec("estop@0")));
    live.apply(10.12);  // "now": the very tick that takes it
    QVERIFY(stop.raised());
    QVERIFY(live.arm(*parseFaultSpec("stim_no_ack@1")));
    live.requestRepair();
    live.apply(10.16);
    live.apply(20.0);
    QCOMPARE(drill.cleared, 1);
    QCOMPARE(drill.injected.size(), std::size_t{1});  // the waiting one was dropped by the repair
    QCOMPARE(live.injectedCount(), std::uint64_t{2});
  }
};

QTEST_GUILESS_MAIN(TstFaultSchedule)
#include "tst_fault_schedule.moc"
