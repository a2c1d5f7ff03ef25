// SafetySupervisor: every check trips to the safe command in the same call, reports the right
// event, and stays latched until therapistReset(); a clean frame passes the command unchanged.
#include "engine/safety/supervisor.h"

#include <QtTest>

#include <cmath>
#include <csignal>
#include <thread>

using namespace reachstim;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SafetyLimits testLimits() {
  SafetyLimits l;
  l.max_charge_uC = {20.0, 15.0, 15.0, 25.0};
  l.angle_min = {-0.5, -1.0, 0.0};
  l.angle_max = {1.5, 1.0, 2.2};
  return l;
}

// Check 9 with an allowed slip of 0.1 rad.
SafetyLimits slipTestLimits() {
  SafetyLimits l = testLimits();
  l.max_locked_slip_rad = 0.1;
  return l;
}

// A frame that passes every check at tick time t.
SensorFrame cleanFrame(double t) {
  SensorFrame f;
  f.time_s = 100.0 + t;  // its own time base: only its advance matters
  f.angles = {0.3, 0.1, 1.0};
  f.angles_valid = true;
  f.brakes_locked = {true, true, true};  // reading locked is never a fault (a release takes its time)
  f.stimulator_ack = true;
  return f;
}

// Differs from ActuatorCommand::safe() in every field, so a pass-through is visible.
ActuatorCommand proposed() {
  ActuatorCommand c;
  c.charge_uC = {10.0, 5.0, 0.0, 20.0};
  c.brakes_lock = {false, true, false};
  return c;
}

TickContext at(std::uint64_t i, bool overrun = false) {
  return TickContext{i, 0.04 * double(i), 0.04 * double(i), overrun};
}

bool isSafe(const ActuatorCommand& c) {
  for (double q : c.charge_uC) {
    if (q != 0.0) {
      return false;
    }
  }
  for (bool locked : c.brakes_lock) {
    if (!locked) {
      return false;
    }
  }
  return true;
}

bool same(const ActuatorCommand& a, const ActuatorCommand& b) {
  return a.charge_uC == b.charge_uC && a.brakes_lock == b.brakes_lock;
}

EmergencyStop* g_signalEStop = nullptr;
extern "C" void onSignal(int) {
  g_signalEStop->raiseFromSignalHandler(EStopSource::Keyboard);  // what a SIGINT handler may do
}

}  // namespace

class TstSupervisor : public QObject {
  Q_OBJECT

  // Runs clean ticks 0..3, then `faulty` at tick 4; checks the trip, the latch and the reset.
  void expectTrip(const SensorFrame& badFrame, const ActuatorCommand& badCommand, EventKind kind,
                  const char* detailPart) {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    Event e;
    for (std::uint64_t i = 0; i < 4; ++i) {
      QVERIFY(same(s.supervise(cleanFrame(at(i).now_s), proposed(), at(i), &e), proposed()));
    }
    const ActuatorCommand out = s.supervise(badFrame, badCommand, at(4), &e);
    QVERIFY2(isSafe(out), "zero charge and all brakes locked in the same call");
    QVERIFY(hasEvent(e));
    QCOMPARE(e.kind, kind);
    QCOMPARE(e.time_s, at(4).now_s);
    QVERIFY2(QByteArray(e.detail.data()).contains(detailPart), e.detail.data());
    QVERIFY(s.latched());
    QCOMPARE(QByteArray(s.lastFaultReason()), QByteArray(e.detail.data()));
    for (std::uint64_t i = 5; i < 10; ++i) {  // clean again, but latched: still safe, no new event
      QVERIFY(isSafe(s.supervise(cleanFrame(at(i).now_s), proposed(), at(i), &e)));
      QVERIFY(!hasEvent(e));
    }
    s.therapistReset();
    QVERIFY(!s.latched());
    QVERIFY(same(s.supervise(cleanFrame(at(10).now_s), proposed(), at(10), &e), proposed()));
    QVERIFY(!hasEvent(e));
  }

 private slots:
  void encoderReadingThatJumpsTrips() {
    SensorFrame f = cleanFrame(at(4).now_s);
    f.angles[2] += 20.0 * M_PI / 180.0;  // in one 40 ms tick: 8.7 rad/s
    expectTrip(f, proposed(), EventKind::SafetyFault, "theta_f encoder jumped");
  }
  void fastButPossibleMotionPasses() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    Event e;
    for (std::uint64_t i = 0; i < 10; ++i) {
      SensorFrame f = cleanFrame(at(i).now_s);
      f.angles[2] = 0.2 + 0.2 * double(i);  // 5 rad/s, under the 6 rad/s limit
      QVERIFY(same(s.supervise(f, proposed(), at(i), &e), proposed()));
    }
  }
  void brakeThatDoesNotLockInTimeTrips() {
    SafetyLimits limits = testLimits();
    limits.brake_response_s = 0.08;  // two ticks
    EmergencyStop estop;
    SafetySupervisor s(limits, estop);
    Event e;
    for (std::uint64_t i = 0; i < 4; ++i) {  // theta_u released (and reading locked: no fault)
      QVERIFY(same(s.supervise(cleanFrame(at(i).now_s), proposed(), at(i), &e), proposed()));
    }
    ActuatorCommand lockAll = proposed();
    lockAll.brakes_lock = {true, true, true};
    SensorFrame open = cleanFrame(0);
    open.brakes_locked = {false, true, true};  // theta_u's brake reads open
    for (std::uint64_t i = 4; i < 6; ++i) {    // told to lock at tick 4: within its allowance
      open.time_s = cleanFrame(at(i).now_s).time_s;
      QVERIFY(same(s.supervise(open, lockAll, at(i), &e), lockAll));
      QVERIFY(!hasEvent(e));
    }
    open.time_s = cleanFrame(at(6).now_s).time_s;
    QVERIFY(isSafe(s.supervise(open, lockAll, at(6), &e)));
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY2(QByteArray(e.detail.data()).contains("theta_u brake does not hold"), e.detail.data());
  }
  // Check 9: a joint held by its brake (phi_u in proposed()) that slides through it further than the
  // allowed slip trips, naming the joint; a released joint (theta_f) moving as far does not.
  void lockedJointSlidingBeyondTheAllowedSlipTrips() {
    EmergencyStop estop;
    SafetySupervisor s(slipTestLimits(), estop);
    Event e;
    const auto anchorTicks = static_cast<std::uint64_t>(std::ceil(kSlipAnchorAfter_s / 0.04)) + 1;
    SensorFrame f = cleanFrame(0);
    for (std::uint64_t i = 0; i < anchorTicks; ++i) {
      f = cleanFrame(at(i).now_s);
      QVERIFY(same(s.supervise(f, proposed(), at(i), &e), proposed()));
    }
    // Held at 0.1 rad; it slides 0.02 rad per tick (0.5 rad/s, no encoder jump), the released elbow too.
    std::uint64_t i = anchorTicks;
    for (; i < anchorTicks + 5; ++i) {  // up to the allowed 0.1 rad: still fine
      f = cleanFrame(at(i).now_s);
      f.angles[1] = 0.1 - 0.02 * double(i - anchorTicks + 1) + 1e-9;
      f.angles[2] = 1.0 - 0.02 * double(i - anchorTicks + 1);
      QVERIFY2(same(s.supervise(f, proposed(), at(i), &e), proposed()), e.detail.data());
    }
    f = cleanFrame(at(i).now_s);
    f.angles[1] = 0.1 - 0.12;
    f.angles[2] = 1.0 - 0.12;
    QVERIFY(isSafe(s.supervise(f, proposed(), at(i), &e)));
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY2(QByteArray(e.detail.data()).contains("brake slip on phi_u: 6.9 deg through the locked brake"),
             e.detail.data());
  }
  // Where a joint is held is taken only once its lock is kSlipAnchorAfter_s old: a joint still stopping
  // against a brake that just locked is not slipping, and a joint released and locked again is held anew.
  void slipIsMeasuredFromWhereTheSettledLockHolds() {
    EmergencyStop estop;
    SafetySupervisor s(slipTestLimits(), estop);
    Event e;
    ActuatorCommand free = proposed();
    free.brakes_lock = {false, false, false};
    std::uint64_t i = 0;
    double angle = 0.1;
    const auto tick = [&](const ActuatorCommand& c) {
      SensorFrame f = cleanFrame(at(i).now_s);
      f.angles[1] = angle;
      const ActuatorCommand out = s.supervise(f, c, at(i), &e);
      ++i;
      return out;
    };
    for (int k = 0; k < 20; ++k, angle -= 0.02) {  // released: moves 0.4 rad
      QVERIFY2(same(tick(free), free), e.detail.data());
    }
    for (int k = 0; k < 10; ++k, angle -= 0.02) {  // locked, still stopping within the first 0.4 s
      QVERIFY2(same(tick(proposed()), proposed()), e.detail.data());
    }
    for (int k = 0; k < 20; ++k) {  // held where it came to rest
      QVERIFY2(same(tick(proposed()), proposed()), e.detail.data());
    }
    angle -= 0.15;
    QVERIFY(isSafe(tick(proposed())));
    QVERIFY2(QByteArray(e.detail.data()).contains("brake slip on phi_u"), e.detail.data());
  }
  void allowedSlipMustBePositive() {
    SafetyLimits limits = testLimits();
    limits.max_locked_slip_rad = kNaN;
    bool named = false;
    for (const std::string& p : SafetySupervisor::preflight(limits)) {
      named = named || p.find("allowed brake slip") != std::string::npos;
    }
    QVERIFY(named);
  }
  void cleanFramesPassTheCommandUnchanged() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    for (std::uint64_t i = 0; i < 100; ++i) {
      Event e = Event::make(0, EventKind::Info, "stale content");
      QVERIFY(same(s.supervise(cleanFrame(at(i).now_s), proposed(), at(i), &e), proposed()));
      QVERIFY(!hasEvent(e));  // always written, empty when nothing happened
    }
    QVERIFY(!s.latched());
    QCOMPARE(QByteArray(s.lastFaultReason()), QByteArray());
    // At exactly the limits is still allowed.
    ActuatorCommand edge = proposed();
    edge.charge_uC = testLimits().max_charge_uC;
    QVERIFY(same(s.supervise(cleanFrame(4.0), edge, at(100), nullptr), edge));
  }

  void chargeAboveCalibratedMax_data() {
    QTest::addColumn<int>("muscle");
    for (Muscle m : kAllMuscles) {
      QTest::newRow(name(m).data()) << int(index(m));
    }
  }
  void chargeAboveCalibratedMax() {
    QFETCH(int, muscle);
    ActuatorCommand c = proposed();
    c.charge_uC[muscle] = testLimits().max_charge_uC[muscle] + 0.01;
    expectTrip(cleanFrame(at(4).now_s), c, EventKind::SafetyFault, name(static_cast<Muscle>(muscle)).data());
  }

  void chargeAboveDeviceLimitEvenWithBadCalibration() {
    SafetyLimits l = testLimits();
    l.max_charge_uC[index(Muscle::Biceps)] = 100.0;  // preflight would refuse this
    EmergencyStop estop;
    SafetySupervisor s(l, estop);
    ActuatorCommand c = proposed();
    c.charge_uC[index(Muscle::Biceps)] = 64.0;
    Event e;
    QVERIFY(isSafe(s.supervise(cleanFrame(0), c, at(0), &e)));
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY(QByteArray(e.detail.data()).contains("device limit"));
  }

  void nanOrNegativeCharge() {
    ActuatorCommand c = proposed();
    c.charge_uC[index(Muscle::DeltoidMedial)] = kNaN;
    expectTrip(cleanFrame(at(4).now_s), c, EventKind::SafetyFault, "deltoid_med");
    c = proposed();
    c.charge_uC[index(Muscle::DeltoidAnterior)] = -1.0;
    expectTrip(cleanFrame(at(4).now_s), c, EventKind::SafetyFault, "deltoid_ant");
  }

  void angleOutOfRange_data() {
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("angle");
    for (Joint j : kAllJoints) {
      const std::string n(name(j));
      QTest::newRow((n + " above").c_str()) << int(index(j)) << testLimits().angle_max[index(j)] + 0.01;
      QTest::newRow((n + " below").c_str()) << int(index(j)) << testLimits().angle_min[index(j)] - 0.01;
      QTest::newRow((n + " NaN").c_str()) << int(index(j)) << kNaN;
      QTest::newRow((n + " inf").c_str()) << int(index(j)) << std::numeric_limits<double>::infinity();
    }
  }
  void angleOutOfRange() {
    QFETCH(int, joint);
    QFETCH(double, angle);
    SensorFrame f = cleanFrame(at(4).now_s);
    f.angles[joint] = angle;
    expectTrip(f, proposed(), EventKind::SafetyFault, name(static_cast<Joint>(joint)).data());
  }

  void staleFrameFaultsAfterTheLimitNotBefore() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);  // stale after 0.2 s
    const SensorFrame frozen = cleanFrame(0.0);
    Event e;
    for (std::uint64_t i = 0; i <= 5; ++i) {  // ages 0 .. 0.2 s: tolerated
      QVERIFY2(same(s.supervise(frozen, proposed(), at(i), &e), proposed()), "within the limit");
    }
    QVERIFY(isSafe(s.supervise(frozen, proposed(), at(6), &e)));  // 0.24 s without a new frame
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY(QByteArray(e.detail.data()).contains("stale"));
  }

  void nanTimeOrInvalidAnglesAreNotFresh() {
    for (int variant = 0; variant < 2; ++variant) {
      EmergencyStop estop;
      SafetySupervisor s(testLimits(), estop);
      Event e;
      s.supervise(cleanFrame(0.0), proposed(), at(0), &e);
      ActuatorCommand out;
      for (std::uint64_t i = 1; i <= 6; ++i) {
        SensorFrame f = cleanFrame(at(i).now_s);
        if (variant == 0) {
          f.time_s = kNaN;
        } else {
          f.angles_valid = false;
          f.angles = {kNaN, kNaN, kNaN};  // meaningless while invalid: no angle fault, but not fresh
        }
        out = s.supervise(f, proposed(), at(i), &e);
        QCOMPARE(s.latched(), i == 6);
      }
      QVERIFY(isSafe(out));
      QVERIFY(QByteArray(e.detail.data()).contains("stale"));
    }
  }

  void missedAcksBeyondTheLimit() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);  // max 2 missed in a row
    Event e;
    SensorFrame f = cleanFrame(0.0);
    f.stimulator_ack = false;  // the first tick is exempt: nothing was sent before it
    QVERIFY(same(s.supervise(f, proposed(), at(0), &e), proposed()));
    for (std::uint64_t i = 1; i <= 2; ++i) {
      f = cleanFrame(at(i).now_s);
      f.stimulator_ack = false;
      QVERIFY(same(s.supervise(f, proposed(), at(i), &e), proposed()));
    }
    f = cleanFrame(at(3).now_s);  // one ack resets the count
    QVERIFY(same(s.supervise(f, proposed(), at(3), &e), proposed()));
    for (std::uint64_t i = 4; i <= 6; ++i) {
      f = cleanFrame(at(i).now_s);
      f.stimulator_ack = false;
      const ActuatorCommand out = s.supervise(f, proposed(), at(i), &e);
      QCOMPARE(isSafe(out), i == 6);
    }
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY(QByteArray(e.detail.data()).contains("3 acks"));
  }

  void oneOverrunIsAnEventRepeatedOverrunsAFault() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);  // more than 2 in a row faults
    Event e;
    QVERIFY(same(s.supervise(cleanFrame(0.0), proposed(), at(0, true), &e), proposed()));
    QCOMPARE(e.kind, EventKind::Overrun);
    QVERIFY(same(s.supervise(cleanFrame(0.04), proposed(), at(1), &e), proposed()));
    QVERIFY(!hasEvent(e));
    for (std::uint64_t i = 2; i <= 3; ++i) {  // two in a row: still events only
      QVERIFY(same(s.supervise(cleanFrame(at(i).now_s), proposed(), at(i, true), &e), proposed()));
      QCOMPARE(e.kind, EventKind::Overrun);
    }
    QVERIFY(isSafe(s.supervise(cleanFrame(at(4).now_s), proposed(), at(4, true), &e)));
    QCOMPARE(e.kind, EventKind::SafetyFault);
    QVERIFY(QByteArray(e.detail.data()).contains("3 consecutive"));
    QVERIFY(s.latched());
  }

  void emergencyStopFromEachSource_data() {
    QTest::addColumn<int>("source");
    for (std::uint8_t src = 0; src < kEStopSourceCount; ++src) {
      QTest::newRow(name(static_cast<EStopSource>(src))) << int(src);
    }
  }
  void emergencyStopFromEachSource() {
    QFETCH(int, source);
    const auto src = static_cast<EStopSource>(source);
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    Event e;
    QVERIFY(same(s.supervise(cleanFrame(0.0), proposed(), at(0), &e), proposed()));
    estop.raise(src);
    QVERIFY(estop.raisedBy(src));
    QVERIFY(isSafe(s.supervise(cleanFrame(0.04), proposed(), at(1), &e)));
    QCOMPARE(e.kind, EventKind::EmergencyStop);
    QVERIFY2(QByteArray(e.detail.data()).contains(name(src)), e.detail.data());
    QVERIFY(isSafe(s.supervise(cleanFrame(0.08), proposed(), at(2), &e)));
    s.therapistReset();
    QVERIFY(!estop.raised());  // the reset also releases the stop request
    QVERIFY(same(s.supervise(cleanFrame(0.12), proposed(), at(3), &e), proposed()));
  }

  void emergencyStopNamesTheFirstSource() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    estop.raise(EStopSource::Udp);
    estop.raise(EStopSource::Button);  // lower-numbered, but second
    Event e;
    QVERIFY(isSafe(s.supervise(cleanFrame(0.0), proposed(), at(0), &e)));
    QVERIFY2(QByteArray(e.detail.data()).contains("udp"), e.detail.data());
    QVERIFY(estop.raisedBy(EStopSource::Button));
    s.therapistReset();
    estop.raise(EStopSource::Keyboard);
    QCOMPARE(estop.firstSource(), EStopSource::Keyboard);  // clear() forgot the old first source
  }

  void emergencyStopFromAnotherThreadAndASignalHandler() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    std::thread gaze([&estop] { estop.raise(EStopSource::GazeIcon); });
    gaze.join();
    QVERIFY(isSafe(s.supervise(cleanFrame(0.0), proposed(), at(0), nullptr)));
    s.therapistReset();

    g_signalEStop = &estop;
    struct sigaction action {};
    action.sa_handler = onSignal;
    struct sigaction previous {};
    QCOMPARE(sigaction(SIGUSR1, &action, &previous), 0);
    QCOMPARE(std::raise(SIGUSR1), 0);
    sigaction(SIGUSR1, &previous, nullptr);
    Event e;
    QVERIFY(isSafe(s.supervise(cleanFrame(0.04), proposed(), at(1), &e)));
    QVERIFY(QByteArray(e.detail.data()).contains("keyboard"));
  }

  void resetWhileTheCausepersistsLatchesAgain() {
    EmergencyStop estop;
    SafetySupervisor s(testLimits(), estop);
    SensorFrame bad = cleanFrame(0.0);
    bad.angles[index(Joint::Elbow)] = 3.0;
    Event e;
    QVERIFY(isSafe(s.supervise(bad, proposed(), at(0), &e)));
    s.therapistReset();
    bad.time_s += 0.04;
    QVERIFY(isSafe(s.supervise(bad, proposed(), at(1), &e)));
    QVERIFY(hasEvent(e));  // a new event for the new latch
    QVERIFY(s.latched());
  }

  void preflightAcceptsGoodLimits() {
    QVERIFY(SafetySupervisor::preflight(testLimits()).empty());
    EmergencyStop estop;
    QVERIFY(SafetySupervisor(testLimits(), estop).preflight().empty());
  }

  void preflightFindsBadLimits_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("max above device") << 0 << "device limit";
    QTest::newRow("uncalibrated muscle") << 1 << "deltoid_post";
    QTest::newRow("NaN max charge") << 2 << "biceps";
    QTest::newRow("empty angle range") << 3 << "theta_f";
    QTest::newRow("NaN angle limit") << 4 << "phi_u";
    QTest::newRow("device limit above 63.5 uC") << 5 << "127 mA";
    QTest::newRow("non-positive staleness") << 6 << "staleness";
    QTest::newRow("negative missed acks") << 7 << "acks";
    QTest::newRow("negative overruns") << 8 << "overruns";
  }
  void preflightFindsBadLimits() {
    QFETCH(int, which);
    QFETCH(QString, mentions);
    SafetyLimits l = testLimits();
    switch (which) {
      case 0:
        l.max_charge_uC[index(Muscle::DeltoidMedial)] = 70.0;
        break;
      case 1:
        l.max_charge_uC[index(Muscle::DeltoidPosterior)] = 0.0;
        break;
      case 2:
        l.max_charge_uC[index(Muscle::Biceps)] = kNaN;
        break;
      case 3:
        l.angle_min[index(Joint::Elbow)] = l.angle_max[index(Joint::Elbow)];
        break;
      case 4:
        l.angle_max[index(Joint::ShoulderRotation)] = kNaN;
        break;
      case 5:
        l.device_max_uC = 80.0;
        break;
      case 6:
        l.sensor_stale_after_s = 0.0;
        break;
      case 7:
        l.max_missed_acks = -1;
        break;
      case 8:
        l.max_consecutive_overruns = -1;
        break;
    }
    const auto problems = SafetySupervisor::preflight(l);
    QCOMPARE(problems.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(problems[0]).contains(mentions), problems[0].c_str());
  }

  void defaultLimitsAreNotUsable() {  // fail safe: an uncalibrated supervisor refuses to start
    const auto problems = SafetySupervisor::preflight(SafetyLimits{});
    QCOMPARE(problems.size(), kMuscleCount + kJointCount);
  }
};

QTEST_GUILESS_MAIN(TstSupervisor)
#include "tst_supervisor.moc"
