// The sequential mover of paper 2.5.1 (Figure 6) on the virtual patient (S1, calibrated as in
// patient_bench.h): one joint at a time in the order shoulder flexion/extension, horizontal rotation,
// elbow, the others braked; joints already within 1 deg stay braked; ShoulderBy/ElbowBy move one joint;
// an unreachable hand target is refused before anything moves; and the slip watch (beyond the paper)
// notices a locked joint pushed through its brake and, with slip correction, drives it back.
#include "engine/control/sign_integral.h"
#include "tests/engine/motion/patient_bench.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::activationOrder;
using reachstim::motion_test::calibrate;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::deg;
using reachstim::motion_test::freshPatient;
using reachstim::motion_test::MoverRun;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runMovement;

namespace {

QString orderText(const std::vector<int>& order) {
  QStringList parts;
  for (int j : order) {
    parts << QString::number(j);
  }
  return parts.join(' ');
}

// The muscles each joint's law drives (paper Table 1).
bool drives(int joint, Muscle m) {
  switch (m) {
    case Muscle::DeltoidMedial:
      return joint == 0;
    case Muscle::DeltoidAnterior:
    case Muscle::DeltoidPosterior:
      return joint == 1;
    case Muscle::Biceps:
      return joint == 2;
  }
  return false;
}

// Every tick: at most one brake released, and only the active joint's; charges only on its muscles, but
// for the biceps holding the locked forearm (MotionConfig::elbow_release_s, elbow_slip_catch).
bool oneJointAtATime(const MoverRun& run, QString* why) {
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    const MoverTick& t = run.ticks[i];
    int released = 0;
    for (int j = 0; j < 3; ++j) {
      if (!t.command.brakes_lock[j]) {
        ++released;
        if (j != t.active_joint) {
          *why = QString("tick %1: brake %2 released while joint %3 is active")
                     .arg(i)
                     .arg(j)
                     .arg(t.active_joint);
          return false;
        }
      }
    }
    if (released > 1) {
      *why = QString("tick %1: %2 brakes released").arg(i).arg(released);
      return false;
    }
    for (Muscle m : kAllMuscles) {
      const bool holdingLockedForearm = m == Muscle::Biceps && t.command.brakes_lock[2];
      if (t.command.charge_uC[index(m)] != 0.0 && !drives(t.active_joint, m) && !holdingLockedForearm) {
        *why = QString("tick %1: %2 stimulated while joint %3 is active")
                   .arg(i)
                   .arg(name(m).data())
                   .arg(t.active_joint);
        return false;
      }
    }
  }
  return true;
}

double biceps(const MoverTick& t) {
  return t.command.charge_uC[index(Muscle::Biceps)];
}

bool everyTickLocked(const MoverRun& run, int joint) {
  for (const MoverTick& t : run.ticks) {
    if (!t.command.brakes_lock[static_cast<std::size_t>(joint)]) {
      return false;
    }
  }
  return true;
}

}  // namespace

class TstSequentialMover : public QObject {
  Q_OBJECT
  CalibratedSubject s1_;

  MoverSetup setupFor(bool slipCorrection) const { return motion_test::moverSetup(s1_, slipCorrection); }
  void prepare(SequentialMover& mover, const MoverSetup& setup) const {
    mover.configure(setup);
    mover.setStoredIntensities(muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC, 0.0);
  }

 private slots:
  void initTestCase() {
    s1_ = calibrate("S1");
    QVERIFY(s1_.patient);
  }

  void jointsMoveOneAtATimeShoulderRotationElbow() {
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    SequentialMover mover;
    prepare(mover, setupFor(true));
    placeAt(*patient, {30 * kDeg, 10 * kDeg, 60 * kDeg});
    const JointArray target{45 * kDeg, 25 * kDeg, 80 * kDeg};
    const MoverRun run = runMovement(*patient, mover, MovementCommand::toAngles(target));
    QVERIFY(run.started);
    QVERIFY(!mover.busy());
    QCOMPARE(mover.targets(), target);
    QString why;
    QVERIFY2(oneJointAtATime(run, &why), qPrintable(why));
    const std::vector<int> order = activationOrder(run);
    QVERIFY2(order.size() >= 3, qPrintable(orderText(order)));
    QCOMPARE((std::vector<int>{order[0], order[1], order[2]}), (std::vector<int>{0, 1, 2}));
    // Every activation after the first three is a counted slip correction.
    QCOMPARE(int(order.size()), 3 + mover.corrections());
    QVERIFY(mover.outcome() != MovementOutcome::Unreachable && mover.outcome() != MovementOutcome::Aborted);
    QVERIFY(mover.activeSeconds() > 0.0 && mover.activeSeconds() <= run.ticks.size() * kSamplePeriod);
    // After the movement nothing is stimulated and everything is locked.
    const MoverTick after = mover.step(patient->read().angles);
    QCOMPARE(after.active_joint, -1);
    QCOMPARE(after.command.brakes_lock, (BrakeArray{true, true, true}));
    QCOMPARE(after.command.charge_uC, (MuscleArray{0, 0, 0, 0}));
    // "Reached" means the arm is there when the movement ends (as the mover saw it in its last tick);
    // a joint left beyond the slip threshold makes it OffTarget.
    const double threshold = setupFor(true).config.slip_threshold_rad;
    double worst = 0.0;
    for (int j = 0; j < 3; ++j) {
      worst = std::max(worst, std::abs(run.measured.back()[j] - target[j]));
    }
    if (mover.outcome() == MovementOutcome::Reached) {
      QVERIFY2(worst <= threshold, qPrintable(QString("Reached with a joint %1 deg off").arg(deg(worst))));
    }
    if (worst > threshold) {
      QVERIFY2(mover.outcome() != MovementOutcome::Reached, qPrintable(orderText(order)));
    }
    // The joint placed last was locked in the last tick; it must stay there after the movement has ended,
    // when neither the outcome nor a correction can account for it any more.
    const int last = order.back();
    const double slide = deg(std::abs(run.finalTruth[last] - run.measured.back()[last]));
    QVERIFY2(slide < 1.5,
             qPrintable(QString("joint %1 slid %2 deg after the movement ended").arg(last).arg(slide)));
  }

  void jointAlreadyWithinOneDegreeStaysBraked() {
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    SequentialMover mover;
    prepare(mover, setupFor(true));
    placeAt(*patient, {30 * kDeg, 10 * kDeg, 60 * kDeg});
    const JointArray here = patient->trueAngles();
    const JointArray target{45 * kDeg, here[1] + 0.4 * kDeg, 80 * kDeg};
    const MoverRun run = runMovement(*patient, mover, MovementCommand::toAngles(target));
    QVERIFY(run.started);
    const std::vector<int> order = activationOrder(run);
    // Shoulder then elbow; the rotation (0.4 deg off) is never activated. A repeated elbow entry is the
    // correction of a slide seen in the watch after the last lock.
    QVERIFY(order.size() >= 2 && order[0] == 0 && order[1] == 2);
    QVERIFY(std::find(order.begin(), order.end(), 1) == order.end());
    QVERIFY(everyTickLocked(run, 1));
    for (const MoverTick& t : run.ticks) {
      QCOMPARE(t.command.charge_uC[index(Muscle::DeltoidAnterior)], 0.0);
      QCOMPARE(t.command.charge_uC[index(Muscle::DeltoidPosterior)], 0.0);
      QVERIFY(std::isnan(t.reference[1]));
    }
  }

  void movementToWhereTheArmIsMovesNothing() {
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    SequentialMover mover;
    prepare(mover, setupFor(true));
    placeAt(*patient, {40 * kDeg, 20 * kDeg, 70 * kDeg});
    const JointArray here = patient->read().angles;
    QVERIFY(mover.start(MovementCommand::toAngles(here), here));
    QVERIFY(!mover.busy());  // every joint within 1 deg: done before the first tick
    QCOMPARE(mover.outcome(), MovementOutcome::Reached);
    const MoverTick t = mover.step(patient->read().angles);
    QCOMPARE(t.active_joint, -1);
    QCOMPARE(t.command.brakes_lock, (BrakeArray{true, true, true}));
    QCOMPARE(t.command.charge_uC, (MuscleArray{0, 0, 0, 0}));
  }

  void shoulderByAndElbowByMoveOnlyTheirJoint_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("joint");
    QTest::addColumn<double>("deltaDeg");
    QTest::newRow("shoulder +15") << int(MovementKind::ShoulderBy) << 0 << 15.0;
    QTest::newRow("shoulder -15") << int(MovementKind::ShoulderBy) << 0 << -15.0;
    QTest::newRow("elbow +20") << int(MovementKind::ElbowBy) << 2 << 20.0;
  }
  void shoulderByAndElbowByMoveOnlyTheirJoint() {
    QFETCH(int, kind);
    QFETCH(int, joint);
    QFETCH(double, deltaDeg);
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    SequentialMover mover;
    prepare(mover, setupFor(true));
    placeAt(*patient, {45 * kDeg, 15 * kDeg, 60 * kDeg});
    // The previous movement's targets: where the relative command starts from (not the noisy reading).
    const JointArray references{45 * kDeg, 15 * kDeg, 60 * kDeg};
    mover.setStoredReferences(references);
    const MovementCommand command = kind == int(MovementKind::ShoulderBy)
                                        ? MovementCommand::shoulderBy(deltaDeg * kDeg)
                                        : MovementCommand::elbowBy(deltaDeg * kDeg);
    const JointArray measuredAtStart = patient->read().angles;
    QVERIFY(mover.start(command, measuredAtStart));
    // The moved joint's target is relative to the stored reference; the other two keep where they are.
    const auto j = static_cast<std::size_t>(joint);
    QCOMPARE(mover.targets()[j], references[j] + deltaDeg * kDeg);
    for (std::size_t k = 0; k < 3; ++k) {
      if (k != j) {
        QCOMPARE(mover.targets()[k], measuredAtStart[k]);
      }
    }
    QCOMPARE(mover.storedReferences(), mover.targets());
    mover.abort();
    QCOMPARE(mover.outcome(), MovementOutcome::Aborted);

    const MoverRun run = runMovement(*patient, mover, command);
    QVERIFY(run.started);
    // Only the commanded joint is activated (a repeat is the correction of its own slide after the lock).
    for (int j : activationOrder(run)) {
      QCOMPARE(j, joint);
    }
    for (int k = 0; k < 3; ++k) {
      if (k != joint) {
        QVERIFY2(everyTickLocked(run, k), qPrintable(QString("joint %1 released").arg(k)));
      }
    }
    QString why;
    QVERIFY2(oneJointAtATime(run, &why), qPrintable(why));
  }

  void unreachableHandTargetIsRefusedBeforeAnythingMoves_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<Eigen::Vector3d>("where");
    QTest::addColumn<QByteArray>("reason");
    QTest::newRow("hand 1.5 m away") << int(MovementKind::HandToPosition) << Eigen::Vector3d(1.5, 0.0, 0.0)
                                     << QByteArray("outside the workspace");
    QTest::newRow("hand at the shoulder")
        << int(MovementKind::HandToPosition) << Eigen::Vector3d(0.0, 0.0, 0.0)
        << QByteArray("outside the workspace");
    QTest::newRow("angles past the 120 deg stop")
        << int(MovementKind::ToJointAngles) << Eigen::Vector3d(130 * kDeg, 0.0, 60 * kDeg)
        << QByteArray("joint range");
    QTest::newRow("not a number") << int(MovementKind::HandToPosition) << Eigen::Vector3d(std::nan(""), 0, 0)
                                  << QByteArray("not finite");
  }
  void unreachableHandTargetIsRefusedBeforeAnythingMoves() {
    QFETCH(int, kind);
    QFETCH(Eigen::Vector3d, where);
    QFETCH(QByteArray, reason);
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    SequentialMover mover;
    prepare(mover, setupFor(true));
    placeAt(*patient, {40 * kDeg, 20 * kDeg, 70 * kDeg});
    const JointArray before = patient->trueAngles();
    const MovementCommand command = kind == int(MovementKind::HandToPosition)
                                        ? MovementCommand::handTo(where)
                                        : MovementCommand::toAngles({where[0], where[1], where[2]});
    QVERIFY(!mover.start(command, patient->read().angles));
    QCOMPARE(mover.outcome(), MovementOutcome::Unreachable);
    QVERIFY(!mover.busy());
    QVERIFY2(std::strstr(mover.failureReason(), reason.constData()) != nullptr, mover.failureReason());
    for (int i = 0; i < 25; ++i) {
      const MoverTick t = mover.step(patient->read().angles);
      QCOMPARE(t.active_joint, -1);
      QCOMPARE(t.command.brakes_lock, (BrakeArray{true, true, true}));
      QCOMPARE(t.command.charge_uC, (MuscleArray{0, 0, 0, 0}));
      patient->send(t.command.charge_uC);
      patient->setBrakes(t.command.brakes_lock);
      patient->advance(kSamplePeriod);
    }
    for (std::size_t j = 0; j < 3; ++j) {
      QVERIFY(std::abs(patient->trueAngles()[j] - before[j]) < 0.2 * kDeg);
    }
    // A later reachable command starts normally (the refusal left no state behind).
    QVERIFY(mover.start(MovementCommand::toAngles(before), patient->read().angles));
    QCOMPARE(mover.failureReason()[0], '\0');
  }

  // A push on the locked horizontal rotation (4 Nm for 0.4 s against its 2.5 Nm brake + 0.3 Nm bearing)
  // while the elbow moves. The slip watch must see it during the elbow's activation; with slip
  // correction the rotation is driven back before the movement ends, without it it stays where it slid.
  // Two locked joints sliding in the same tick are two slips, each reported (the soak found a tick where
  // the rotation and the elbow slipped together and only the elbow's event was published).
  void twoJointsSlippingInOneTickAreBothReported() {
    SequentialMover mover;
    prepare(mover, setupFor(true));
    const JointArray still{45 * kDeg, 15 * kDeg, 60 * kDeg};
    QVERIFY(mover.step(still).slipped == (std::array<bool, kJointCount>{}));  // the lock angles
    const MoverTick tick = mover.step({45 * kDeg, 18 * kDeg, 57 * kDeg});
    QVERIFY(!tick.slipped[0]);
    QVERIFY(tick.slipped[1] && tick.slipped[2]);
    QCOMPARE(mover.slips(), 2);
  }

  // A stop (abort) locks the joint that was moving where it is: if it goes on sliding through its brake,
  // that is a slip of its own, even when an earlier episode of that joint was still open (the soak's
  // forearm that fell 38 deg after a stop, never reported).
  void aJointSlidingOnAfterAStopIsASlip() {
    SequentialMover mover;
    prepare(mover, setupFor(true));
    JointArray q{45 * kDeg, 15 * kDeg, 60 * kDeg};
    mover.step(q);
    q[2] -= 3 * kDeg;  // an earlier slip of the elbow: its episode opens
    QVERIFY(mover.step(q).slipped[2]);
    QVERIFY(mover.start(MovementCommand::elbowBy(30 * kDeg), q));
    int ticks = 0;
    MoverTick tick;
    while ((tick = mover.step(q)).active_joint != 2 && ++ticks < 200) {
    }
    QCOMPARE(tick.active_joint, 2);
    for (int i = 0; i < 5; ++i) {  // the forearm moves under control
      q[2] += 1 * kDeg;
      mover.step(q);
    }
    mover.abort();
    const int before = mover.slips();
    q[2] += 0.5 * kDeg;  // still within the threshold of where it was stopped
    QVERIFY(!mover.step(q).slipped[2]);
    q[2] += 3 * kDeg;  // sliding on through the locked brake
    QVERIFY(mover.step(q).slipped[2]);
    QCOMPARE(mover.slips(), before + 1);
  }

  // Where a stopped joint's slip is measured from (the soak's trial 304: the shoulder coasted up 0.9 deg
  // after the stop, then slid 1.8 deg down through its engaged brake, unreported): a joint stopped with its
  // brake released is caught one tick later, where it then is; one stopped in its ramp-up was already held.
  void aStoppedJointIsWatchedFromWhereItsBrakeHoldsIt() {
    for (const bool stoppedInRampUp : {false, true}) {
      SequentialMover mover;
      prepare(mover, setupFor(true));
      JointArray q{45 * kDeg, 15 * kDeg, 60 * kDeg};
      mover.step(q);
      QVERIFY(mover.start(MovementCommand::toAngles({65 * kDeg, 15 * kDeg, 60 * kDeg}), q));
      int ticks = 0;
      MoverTick tick;
      const JointPhase stopIn = stoppedInRampUp ? JointPhase::RampUp : JointPhase::Active;
      while (((tick = mover.step(q)).active_joint != 0 || tick.phase != stopIn) && ++ticks < 400) {
      }
      QCOMPARE(tick.phase, stopIn);
      for (int i = 0; i < 3 && !stoppedInRampUp; ++i) {
        q[0] += 0.5 * kDeg;  // the shoulder moves under control
        mover.step(q);
      }
      mover.abort();
      const int before = mover.slips();
      q[0] += 1.0 * kDeg;  // coasting in the tick the brake engages (a held joint: slid 1 deg through it)
      QVERIFY(!mover.step(q).slipped[0]);
      q[0] -= 1.6 * kDeg;  // back down: 1.6 deg from where the brake caught it, 0.6 from the stop's angle
      QCOMPARE(mover.step(q).slipped[0], !stoppedInRampUp);
      q[0] += 2.2 * kDeg;  // 1.6 deg above the stop's angle
      mover.step(q);
      QCOMPARE(mover.slips(), before + 1);
    }
  }

  // The cohort's forearm that slid 10 deg through its locked elbow brake while the shoulder lowered
  // (MotionConfig::elbow_slip_catch): once the locked elbow has slid down by the slip threshold, the biceps
  // holds it with the charge it was locked with, its brake still locked, until the movement ends; a slide
  // up (flexion) is not caught, and the paper's controller (no catch) leaves the biceps off.
  void aLockedElbowSlidingDownIsCaughtByTheBiceps_data() {
    QTest::addColumn<bool>("catchOn");
    QTest::addColumn<double>("slideDeg");  // per tick, of the locked elbow
    QTest::addColumn<bool>("caught");
    QTest::newRow("sliding down") << true << -0.5 << true;
    QTest::newRow("sliding up") << true << 0.5 << false;
    QTest::newRow("no catch") << false << -0.5 << false;
  }
  void aLockedElbowSlidingDownIsCaughtByTheBiceps() {
    QFETCH(bool, catchOn);
    QFETCH(double, slideDeg);
    QFETCH(bool, caught);
    MoverSetup setup = setupFor(true);
    setup.config.elbow_slip_catch = catchOn;
    SequentialMover mover;
    mover.configure(setup);
    constexpr double kLocked_uC = 4.0;  // the charge the forearm was last locked with
    mover.setStoredIntensities(muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC,
                               kLocked_uC);
    JointArray q{45 * kDeg, 15 * kDeg, 60 * kDeg};
    mover.step(q);
    QVERIFY(
        mover.start(MovementCommand::toAngles({25 * kDeg, 15 * kDeg, 60 * kDeg}), q));  // the shoulder only
    double biceps = -1.0;
    for (int i = 0; i < 6; ++i) {  // 3 deg in 0.24 s, the shoulder in its ramp-up
      q[2] += slideDeg * kDeg;
      const MoverTick tick = mover.step(q);
      QVERIFY(tick.command.brakes_lock[2]);
      QCOMPARE(tick.active_joint, 0);
      biceps = tick.command.charge_uC[index(Muscle::Biceps)];
    }
    QCOMPARE(biceps, caught ? kLocked_uC : 0.0);
    mover.abort();  // a stop: nothing holds it any more but the brake
    QCOMPARE(mover.step(q).command.charge_uC[index(Muscle::Biceps)], 0.0);
  }

  // Released at the movement's end, a caught forearm slid again in the next movement (cohort seed 1: R07 and
  // R16), and one sliding while the mover was idle in the tracker check was not caught at all (seed 4: R04).
  // The catch holds while the mover is busy and, when its caller allows it, while idle (the tracker check,
  // the questions); not allowed (the therapist's pause), it is kept without stimulating and holds again from
  // the next movement's first tick, until the elbow's own law moves it. A stop releases it and nothing is
  // caught again until the next movement starts.
  void aCaughtElbowStaysHeldUntilTheElbowMovesAgain() {
    SequentialMover mover;
    mover.configure(setupFor(true));
    constexpr double kLocked_uC = 4.0;
    mover.setStoredIntensities(muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC,
                               kLocked_uC);
    JointArray q{45 * kDeg, 15 * kDeg, 60 * kDeg};
    constexpr bool kHoldWhileIdle = true;
    mover.step(q, kHoldWhileIdle);
    QVERIFY(!mover.busy());
    for (int i = 0; i < 4; ++i) {  // slides 2 deg while the mover is idle
      q[2] -= 0.5 * kDeg;
      mover.step(q, kHoldWhileIdle);
    }
    QCOMPARE(biceps(mover.step(q, kHoldWhileIdle)), kLocked_uC);
    QCOMPARE(biceps(mover.step(q)), 0.0);  // paused: nothing stimulates
    // A shoulder movement that tracks its reference exactly: caught from its first tick, throughout.
    QVERIFY(mover.start(MovementCommand::toAngles({40 * kDeg, 15 * kDeg, q[2]}), q));
    int ticks = 0;
    for (; mover.busy() && ticks < 600; ++ticks) {
      const MoverTick tick = mover.step(q);
      QCOMPARE(biceps(tick), kLocked_uC);
      QVERIFY(tick.command.brakes_lock[2]);
      if (std::isfinite(tick.reference[0])) {
        q[0] = tick.reference[0];
      }
    }
    QVERIFY2(!mover.busy(), qPrintable(QString("still busy after %1 ticks").arg(ticks)));
    for (int i = 0; i < 50; ++i) {
      QCOMPARE(biceps(mover.step(q, kHoldWhileIdle)), kLocked_uC);
      QCOMPARE(biceps(mover.step(q)), 0.0);
    }
    // The elbow's own activation takes over from the catch once its brake is released.
    QVERIFY(mover.start(MovementCommand::toAngles({q[0], 15 * kDeg, q[2] + 10 * kDeg}), q));
    bool elbowActive = false;
    for (int i = 0; i < 600 && mover.busy() && !elbowActive; ++i) {
      const MoverTick tick = mover.step(q);
      if (tick.active_joint == 2 && tick.phase == JointPhase::RampUp) {
        QVERIFY(biceps(tick) >= kLocked_uC);
      }
      elbowActive = tick.active_joint == 2 && tick.phase == JointPhase::Active;
    }
    QVERIFY(elbowActive);
    mover.abort();
    QCOMPARE(biceps(mover.step(q)), 0.0);
    for (int i = 0; i < 6; ++i) {  // after a stop a slide is reported, never answered with stimulation
      q[2] -= 0.5 * kDeg;
      QCOMPARE(biceps(mover.step(q)), 0.0);
    }
  }

  // After the elbow locks, the biceps lets go over MotionConfig::elbow_release_s (the paper: at once) once
  // the forearm has slid through its brake in the trial (elbow_release_after_a_slide), and a slide in the
  // release is caught at elbow_release_catch_rad, before the slip threshold.
  void theBicepsLetsGoOfALockedForearmGradually_data() {
    QTest::addColumn<bool>("ours");
    QTest::addColumn<bool>("slidBefore");  // the forearm slid 2 deg, and was caught, before the movement
    QTest::addColumn<bool>("slide");       // it slides 1 deg in the release
    QTest::newRow("ours, after a slide, held") << true << true << false;
    QTest::newRow("ours, after a slide, sliding 1 deg") << true << true << true;
    QTest::newRow("ours, no slide yet") << true << false << false;
    QTest::newRow("the paper's, after a slide") << false << true << false;
  }
  void theBicepsLetsGoOfALockedForearmGradually() {
    QFETCH(bool, ours);
    QFETCH(bool, slidBefore);
    QFETCH(bool, slide);
    MoverSetup setup = setupFor(true);
    if (!ours) {
      setup.config.elbow_release_s = 0.0;
      setup.config.elbow_slip_catch = false;
    }
    SequentialMover mover;
    prepare(mover, setup);
    JointArray q{30 * kDeg, 0.0, 62 * kDeg};
    mover.step(q);
    for (int i = 0; i < 4 && slidBefore; ++i) {
      q[2] -= 0.5 * kDeg;
      mover.step(q);
    }
    QVERIFY(mover.start(MovementCommand::toAngles({30 * kDeg, 0.0, 70 * kDeg}), q));
    double lockCharge = 0.0;
    for (int i = 0; i < 600 && mover.busy(); ++i) {
      const MoverTick tick = mover.step(q);
      if (tick.active_joint == 2 && tick.phase == JointPhase::Active) {
        q[2] = std::min(q[2] + 0.4 * kDeg, 70 * kDeg);  // the forearm rises to the target
      }
      if (tick.active_joint == 2 && tick.phase == JointPhase::Locking) {
        lockCharge = biceps(tick);
        break;
      }
    }
    QVERIFY2(lockCharge > 0.0, "the elbow locked with a charge");
    std::vector<double> after;
    const int releaseTicks = static_cast<int>(std::lround(MotionConfig{}.elbow_release_s / kSamplePeriod));
    for (int i = 0; i < releaseTicks + 5; ++i) {
      if (slide && i == 5) {
        q[2] -= 1.0 * kDeg;  // below the 1.5 deg slip threshold
      }
      after.push_back(biceps(mover.step(q, true)));  // the watch after the lock, then the tracker check
    }
    if (!ours || !slidBefore) {
      QCOMPARE(after.front(), 0.0);
    } else if (!slide) {
      for (int i = 1; i < releaseTicks - 1; ++i) {
        QVERIFY2(
            after[i] > 0.0 && after[i] < after[i - 1],
            qPrintable(
                QString("tick %1 after the lock: %2 uC, before %3").arg(i).arg(after[i]).arg(after[i - 1])));
      }
      QVERIFY(after.front() < lockCharge);
      QCOMPARE(after[releaseTicks - 1], 0.0);  // let go within the release: only the brake holds it
      QCOMPARE(after.back(), 0.0);
    } else {
      QCOMPARE(after[5], lockCharge);  // caught at once, with the charge it was locked with
      QCOMPARE(after.back(), lockCharge);
    }
  }

  // A shoulder that does not sink (a weight support that nearly balances the arm, the cohort's R15): lowering
  // it, our law relaxes the medial deltoid below its set-up threshold, down to zero
  // (MotionConfig::shoulder_relaxes_to_zero); the paper's stays at the threshold, still contracting.
  void aShoulderThatDoesNotSinkIsRelaxedBelowItsThreshold_data() {
    QTest::addColumn<bool>("relaxes");
    QTest::newRow("ours") << true;
    QTest::newRow("paper's bound") << false;
  }
  void aShoulderThatDoesNotSinkIsRelaxedBelowItsThreshold() {
    QFETCH(bool, relaxes);
    MoverSetup setup = setupFor(true);
    setup.config.shoulder_relaxes_to_zero = relaxes;
    SequentialMover mover;
    prepare(mover, setup);
    const double threshold = muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC;
    mover.setStoredIntensities(2.0 * threshold, 0.0);  // the law starts above the threshold, not on it
    const JointArray q{40 * kDeg, 0.0, 60 * kDeg};     // stays where it is, however the law drives it
    mover.step(q);
    QVERIFY(mover.start(MovementCommand::toAngles({20 * kDeg, 0.0, 60 * kDeg}), q));
    std::vector<double> charges;  // of the shoulder's active ticks
    for (int i = 0; i < 400 && mover.busy(); ++i) {
      const MoverTick tick = mover.step(q);
      if (tick.active_joint == 0 && tick.phase == JointPhase::Active) {
        charges.push_back(tick.command.charge_uC[index(Muscle::DeltoidMedial)]);
      }
    }
    const double lowest = charges.empty() ? 1e9 : *std::min_element(charges.begin(), charges.end());
    QVERIFY(lowest < 1e9);  // the shoulder's law ran
    if (relaxes) {
      QVERIFY2(lowest < 0.5 * threshold,
               qPrintable(QString("lowest %1 uC, threshold %2").arg(lowest).arg(threshold)));
      QVERIFY(lowest >= 0.0);
      // Only after the threshold held the arm up for shoulder_relax_after_s (the dead zone below it is
      // where the RST's linear model swung R06's shoulder): every active tick before the first one below
      // the threshold, that long, sat on it.
      const auto below =
          std::find_if(charges.begin(), charges.end(), [&](double u) { return u < threshold - 1e-9; });
      const int pinnedTicks =
          static_cast<int>(std::lround(setup.config.shoulder_relax_after_s / kSamplePeriod));
      QVERIFY(below - charges.begin() >= pinnedTicks);
      for (auto it = below - pinnedTicks; it != below; ++it) {
        QVERIFY2(std::abs(*it - threshold) < 1e-9,
                 qPrintable(QString("active tick %1: %2 uC, %3 ticks before the first below the threshold")
                                .arg(it - charges.begin())
                                .arg(*it)
                                .arg(below - it)));
      }
    } else {
      QVERIFY2(std::abs(lowest - threshold) < 1e-9,
               qPrintable(QString("lowest %1 uC, threshold %2").arg(lowest).arg(threshold)));
    }
  }

  // A shoulder that sinks as its reference asks is never driven below the threshold: the RST's model knows
  // nothing of the muscle's dead zone there.
  void aShoulderThatSinksAsAskedStaysAtItsThreshold() {
    SequentialMover mover;
    prepare(mover, setupFor(true));
    const double threshold = muscle(s1_.calibration.stimulation, Muscle::DeltoidMedial).threshold_uC;
    JointArray q{40 * kDeg, 0.0, 60 * kDeg};
    mover.step(q);
    QVERIFY(mover.start(MovementCommand::toAngles({20 * kDeg, 0.0, 60 * kDeg}), q));
    double lowest = 1e9;
    for (int i = 0; i < 400 && mover.busy(); ++i) {
      const MoverTick tick = mover.step(q);
      if (tick.active_joint == 0 && tick.phase == JointPhase::Active) {
        lowest = std::min(lowest, tick.command.charge_uC[index(Muscle::DeltoidMedial)]);
        q[0] = tick.reference[0];  // follows the reference exactly
      }
    }
    QVERIFY(!mover.busy());
    QVERIFY2(lowest < 1e9 && lowest >= threshold - 1e-9,
             qPrintable(QString("lowest %1 uC, threshold %2").arg(lowest).arg(threshold)));
  }

  void slipOnALockedJointIsWatchedAndCorrected_data() {
    QTest::addColumn<bool>("correction");
    QTest::addColumn<double>("rotationSlope");
    // 0.02 uC/sample: a rotation law that settles where it stops (tst_rotation_law_on_patient), so that
    // what is tested is the mover's correction, not the law's own overshoot.
    QTest::newRow("correction, settling rotation law") << true << 0.02;
    QTest::newRow("no correction, settling rotation law") << false << 0.02;
    QTest::newRow("correction, shipped slope") << true << MotionConfig{}.rotation_slope_uC;
    QTest::newRow("correction, the paper's printed slope 0.3 misses")
        << true << control::kPaperRotationSlope_uC;
  }
  void slipOnALockedJointIsWatchedAndCorrected() {
    QFETCH(bool, correction);
    QFETCH(double, rotationSlope);
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    MoverSetup setup = setupFor(correction);
    setup.config.rotation_slope_uC = rotationSlope;
    SequentialMover mover;
    prepare(mover, setup);
    placeAt(*patient, {40 * kDeg, 20 * kDeg, 60 * kDeg});
    const JointArray start = patient->read().angles;
    const JointArray target{start[0], start[1], 80 * kDeg};  // only the elbow has to move
    int firstRotationSlip = -1;
    const MoverRun run = runMovement(*patient, mover, MovementCommand::toAngles(target), [&](int i) {
      sim::FaultInjection faults;
      if (i >= 5 && i < 15) {
        faults.extra_load_Nm[index(Joint::ShoulderRotation)] = 4.0;
      }
      patient->setFaults(faults);
    });
    for (std::size_t i = 0; i < run.ticks.size(); ++i) {
      if (run.ticks[i].slipped[1] && firstRotationSlip < 0) {
        firstRotationSlip = static_cast<int>(i);
      }
    }
    QVERIFY(run.started);
    QVERIFY(mover.slips() >= 1);
    QVERIFY2(firstRotationSlip >= 5, qPrintable(QString::number(firstRotationSlip)));
    // Seen while the elbow was still the active joint, with the rotation brake locked.
    QCOMPARE(run.ticks[static_cast<std::size_t>(firstRotationSlip)].active_joint, 2);
    QVERIFY(run.ticks[static_cast<std::size_t>(firstRotationSlip)].command.brakes_lock[1]);
    // One push, one slip episode, however far the joint slid (17-19 deg here).
    int rotationSlipsWhileElbowActive = 0;
    for (const MoverTick& t : run.ticks) {
      if (t.active_joint != 2) {
        break;
      }
      rotationSlipsWhileElbowActive += t.slipped[1] ? 1 : 0;
    }
    QCOMPARE(rotationSlipsWhileElbowActive, 1);
    QString why;
    QVERIFY2(oneJointAtATime(run, &why), qPrintable(why));
    const std::vector<int> order = activationOrder(run);
    QCOMPARE(order.front(), 2);
    const double rotationOff = deg(std::abs(run.finalMeasured[1] - target[1]));
    if (!correction) {
      QCOMPARE(mover.corrections(), 0);
      QCOMPARE(std::count(order.begin(), order.end(), 1), 0L);
      QVERIFY2(rotationOff > 3.0, qPrintable(QString::number(rotationOff)));  // it stays where it slid
      QCOMPARE(int(mover.outcome()), int(MovementOutcome::OffTarget));
      return;
    }
    QVERIFY(mover.corrections() >= 1);
    QVERIFY2(std::count(order.begin(), order.end(), 1) >= 1, qPrintable(orderText(order)));
    // The corrective activation drove the rotation back into the 1 deg band and locked it there...
    int lastRotationActive = -1;
    for (std::size_t i = 0; i < run.ticks.size(); ++i) {
      if (run.ticks[i].active_joint == 1 && run.ticks[i].phase == JointPhase::Active) {
        lastRotationActive = static_cast<int>(i);
      }
    }
    QVERIFY(lastRotationActive > firstRotationSlip);
    const double lockedOff =
        deg(std::abs(run.measured[static_cast<std::size_t>(lastRotationActive)][1] - target[1]));
    qInfo("slope %.2f: locked %.2f deg off, %.2f deg off at the end, order %s", rotationSlope, lockedOff,
          rotationOff, qPrintable(orderText(order)));
    if (rotationSlope == control::kPaperRotationSlope_uC) {
      // The paper's printed c_r = 0.3 uC/sample, shown for what it does: its corrective activations lock up
      // to 2 deg early (the 80 ms lead) and each slides past the target after the lock, so two corrections
      // leave the rotation far off (measured: 11.3 deg). This is why motion_config.h ships 0.1.
      QVERIFY2(rotationOff > 5.0, qPrintable(QString("%1 deg off with c_r = 0.3").arg(rotationOff)));
      return;
    }
    // With the approach speed bound and the 0.5 deg lock band (motion_config.h) the corrective activation
    // locks inside the 1 deg band (measured 0.1 deg; 2.6 deg before the bound, issue 14).
    QVERIFY2(lockedOff < 1.0, qPrintable(QString::number(lockedOff)));
    // ...and it is still there when the movement ends (1 deg band plus the law's own settling after the
    // lock, up to 1 deg for the 0.02 uC/sample law; 1.9 deg is typical here).
    QVERIFY2(rotationOff < 2.5,
             qPrintable(QString("%1 deg off, order %2").arg(rotationOff).arg(orderText(order))));
  }
};

QTEST_GUILESS_MAIN(TstSequentialMover)
#include "tst_sequential_mover.moc"
