// The one parser of `--fault KIND@T` and the schedule the trial loop applies: every kind and joint is
// read as written, anything else is refused with a message naming the problem, and each fault is injected
// once, at the first tick whose time is >= T.
#include "app/bedside/fault_schedule.h"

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
};

QTEST_GUILESS_MAIN(TstFaultSchedule)
#include "tst_fault_schedule.moc"
