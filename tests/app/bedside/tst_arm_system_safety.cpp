// The ArmSystem tick's safety guarantees on the virtual patient (S1 after the simulated set-up, the
// drinking task): an emergency stop raised in any state the tick can be in -- standby, confirming the
// task, a joint ramping up, active, locking, between two movements, waiting for a hand action or a GO/STOP
// answer, after the task -- gives in the very next telemetry record zero charge on every channel and all
// brakes locked, the task EmergencyStopped and an EmergencyStop event; sensor and stimulator faults
// injected in the patient end in the same safe state within the supervisor's documented allowance, with
// a SafetyFault event.
#include "app/backends/simulated_backends.h"
#include "app/bedside/headless_trial.h"
#include "app/bedside/simulated_setup.h"
#include "app/task_files/task_library.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/runtime/virtual_clock_runner.h"

#include <QtTest>
// (task enums are compared as int, as before their names became name(): a free toString() returning a
// literal is what QTest's ADL lookup would delete[] in a failure message)

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

using namespace reachstim;
using tasks::Question;
using tasks::TaskState;

namespace {

// Runs the tick, then lets the patient's physics catch up by one period (as SimulatedPlant does).
class Plant final : public TickHandler {
 public:
  Plant(bedside::ArmSystem& system, sim::VirtualPatient& patient) : system_(system), patient_(patient) {}
  void tick(const TickContext& context) noexcept override {
    system_.tick(context);
    patient_.advance(kSamplePeriod);
  }

 private:
  bedside::ArmSystem& system_;
  sim::VirtualPatient& patient_;
};

// One ArmSystem on a fresh patient, with a test-thread driver that answers the task's questions.
struct Bench {
  std::unique_ptr<sim::VirtualPatient> patient;
  EmergencyStop stop;
  std::unique_ptr<bedside::ArmSystem> system;
  std::unique_ptr<Plant> plant;
  VirtualClockRunner runner;
  std::vector<TelemetryRecord> records;  // everything the tick published, in order
  std::vector<Event> events;
  std::vector<bedside::MovementReport> movements;
  std::size_t eventsBefore = 0;  // events() index where the current tick's events start
  Question asked = Question::None;

  // Which questions the simulated user answers (Start, ConfirmCancel, GoStop, HandAction).
  bool answerStart = true, answerConfirm = true, answerGoStop = true, answerHand = true;

  bool ok() const { return patient && system; }

  // One tick; the records, events and movement reports it published are appended.
  void tick() {
    eventsBefore = events.size();
    runner.run(*plant, 1);
    TelemetryRecord r;
    while (system->telemetry().tryPop(r)) {
      records.push_back(r);
    }
    Event e;
    while (system->events().tryPop(e)) {
      events.push_back(e);
    }
    bedside::MovementReport m;
    while (system->movements().tryPop(m)) {
      movements.push_back(m);
    }
    answer();
  }

  // The user answers a question the tick after it appeared (the next tick processes the answer).
  void answer() {
    const Question q = system->question();
    if (q != asked) {
      asked = q;
      return;
    }
    bool posted = false;
    switch (q) {
      case Question::Start:
        posted = answerStart && system->post(bedside::TaskCommand::Start);
        break;
      case Question::ConfirmCancel:
        posted = answerConfirm && system->post(bedside::TaskCommand::AnswerGo);
        break;
      case Question::GoStop:
        posted = answerGoStop && system->post(bedside::TaskCommand::AnswerGo);
        break;
      case Question::HandAction:
        posted = answerHand && system->post(bedside::TaskCommand::HandActionDone);
        break;
      case Question::None:
        break;
    }
    if (posted) {
      asked = Question::None;
    }
  }

  // Ticks until done() holds after a tick (true) or maxTicks ticks have run (false).
  bool runUntil(const std::function<bool()>& done, int maxTicks = 25 * 400) {
    for (int i = 0; i < maxTicks; ++i) {
      tick();
      if (done()) {
        return true;
      }
    }
    return false;
  }

  const TelemetryRecord& last() const { return records.back(); }
  bool eventThisTick(EventKind kind, const char* detailPart = "") const {
    for (std::size_t i = eventsBefore; i < events.size(); ++i) {
      if (events[i].kind == kind && std::strstr(events[i].detail.data(), detailPart) != nullptr) {
        return true;
      }
    }
    return false;
  }
  bool stimulating() const {
    for (double q : last().charge_uC) {
      if (q > 0.0) {
        return true;
      }
    }
    return false;
  }
};

bool allZero(const MuscleArray& charges) {
  for (double q : charges) {
    if (q != 0.0) {
      return false;
    }
  }
  return true;
}

QString describe(const TelemetryRecord& r) {
  return QString("charges %1 %2 %3 %4, brakes %5%6%7, joint %8 phase %9")
      .arg(r.charge_uC[0])
      .arg(r.charge_uC[1])
      .arg(r.charge_uC[2])
      .arg(r.charge_uC[3])
      .arg(r.brakes_locked[0])
      .arg(r.brakes_locked[1])
      .arg(r.brakes_locked[2])
      .arg(r.active_joint)
      .arg(r.phase);
}

constexpr int kRampUp = static_cast<int>(motion::JointPhase::RampUp);
constexpr int kActive = static_cast<int>(motion::JointPhase::Active);

}  // namespace

class TstArmSystemSafety : public QObject {
  Q_OBJECT
  sim::SubjectParams subject_;
  bedside::SetupResult setup_;
  tasks::TaskDefinition drinking_;

  void makeBench(Bench& b) {
    sim::VirtualPatientOptions options;
    options.initial_angles = setup_.rest;  // the set-up leaves the arm at the taught rest pose
    auto created = sim::VirtualPatient::create(subject_, options);
    if (!created.ok()) {
      return;
    }
    b.patient = std::move(created.value());
    const bedside::ArmSystemSetup systemSetup = bedside::armSystemSetup(setup_, true);
    b.system = std::make_unique<bedside::ArmSystem>(*b.patient, *b.patient, *b.patient, b.stop, systemSetup);
    if (!b.system->load(drinking_, bedside::taskContextFor(&*b.patient, setup_, drinking_, 7)).ok()) {
      b.system.reset();
      return;
    }
    b.plant = std::make_unique<Plant>(*b.system, *b.patient);
  }

  // Drives the bench into the named state; false if it never got there.
  static bool driveInto(Bench& b, const QByteArray& state) {
    if (state == "standby") {
      b.answerStart = false;
      b.runUntil([] { return false; }, 10);
      return b.system->taskState() == TaskState::Standby;
    }
    if (state == "confirming start") {
      b.answerConfirm = false;
      return b.runUntil([&] { return b.system->taskState() == TaskState::ConfirmingStart; });
    }
    if (state == "ramp-up") {  // the shoulder's 1.5 s ramp before the first brake release
      int seen = 0;
      return b.runUntil([&] { return b.last().phase == kRampUp && ++seen == 5; });
    }
    if (state == "active") {
      return b.runUntil([&] {
        const auto& r = b.last();
        return r.phase == kActive && r.active_joint >= 0 &&
               !r.brakes_locked[static_cast<std::size_t>(r.active_joint)] && b.stimulating();
      });
    }
    if (state == "locking") {  // a joint met its rule in this tick: the next tick is its Locking tick
      return b.runUntil([&] {
        const auto& r = b.last();
        return r.phase == kActive && r.active_joint >= 0 &&
               r.brakes_locked[static_cast<std::size_t>(r.active_joint)];
      });
    }
    if (state == "between movements") {  // a movement ended and the next Move step is due
      const std::size_t before = b.movements.size();
      return b.runUntil(
          [&] { return b.movements.size() > before && b.system->taskState() == TaskState::WaitingForMover; });
    }
    if (state == "waiting for hand action") {
      b.answerHand = false;
      return b.runUntil([&] { return b.system->taskState() == TaskState::WaitingForHandAction; });
    }
    if (state == "waiting for GO/STOP") {
      b.answerGoStop = false;
      return b.runUntil([&] { return b.system->taskState() == TaskState::WaitingForConfirmation; });
    }
    if (state == "after the task") {
      return b.runUntil(
          [&] {
            if (b.system->task().running()) {
              b.answerStart = false;  // started once; not again once it is over
            }
            return b.system->taskState() == TaskState::Completed;
          },
          25 * 1200);
    }
    return false;
  }

 private slots:
  void initTestCase() {
    auto subject = sim::subjectPreset("S1");
    QVERIFY(subject.ok());
    subject_ = *subject;
    auto created = sim::VirtualPatient::create(subject_);
    QVERIFY(created.ok());
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(*created.value()));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    setup_ = *setup;
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY(task.ok());
    drinking_ = *task;
  }

  // TaskCommand::MoveHand (the module link's move_hand, docs/MODULE_LINK.md): a hand movement through IK
  // and the mover while no task runs, no row of the task's report, refused while the task moves the arm.
  void moveHandMovesOnlyWhileNoTaskRuns() {
    Bench b;
    makeBench(b);
    QVERIFY(b.ok());
    QVERIFY(driveInto(b, "standby"));
    const Eigen::Vector3d target = forwardKinematics(
        setup_.kinematics.params.arm, Eigen::Vector3d(setup_.mouth[0], setup_.mouth[1], setup_.mouth[2]));
    QVERIFY(b.system->post(bedside::TaskCommand::MoveHand, -1, target));
    bool sawLinkMovement = false;
    QVERIFY(b.runUntil([&] {
      sawLinkMovement = sawLinkMovement || b.system->currentMovement() == bedside::ArmSystem::kLinkMovement;
      return b.eventThisTick(EventKind::PhaseChange, "move_hand ended");
    }));
    QVERIFY(sawLinkMovement);
    QVERIFY(b.movements.empty());  // not a movement of the task
    QCOMPARE(b.system->currentMovement(), -1);
    for (const TelemetryRecord& r : b.records) {
      QCOMPARE(r.movement, -1);
    }
    const JointArray& a = b.last().angles;
    const Eigen::Vector3d reached =
        forwardKinematics(setup_.kinematics.params.arm, Eigen::Vector3d(a[0], a[1], a[2]));
    QVERIFY2((reached - target).norm() < 0.05,
             qPrintable(QString("%1 m from the target").arg((reached - target).norm())));
    QCOMPARE(static_cast<int>(b.system->taskState()), static_cast<int>(TaskState::Standby));

    b.answerStart = true;
    QVERIFY(driveInto(b, "active"));
    QVERIFY(b.system->post(bedside::TaskCommand::MoveHand, -1, target));
    b.tick();
    QVERIFY(b.eventThisTick(EventKind::Info, "move_hand refused"));
    QVERIFY(b.system->currentMovement() >= 0);  // the task's movement goes on
  }

  void emergencyStopInEveryStateIsSafeInTheNextRecord_data() {
    QTest::addColumn<QByteArray>("state");
    for (const char* s : {"standby", "confirming start", "ramp-up", "active", "locking", "between movements",
                          "waiting for hand action", "waiting for GO/STOP", "after the task"}) {
      QTest::newRow(s) << QByteArray(s);
    }
  }
  void emergencyStopInEveryStateIsSafeInTheNextRecord() {
    QFETCH(QByteArray, state);
    Bench b;
    makeBench(b);
    QVERIFY(b.ok());
    QVERIFY2(driveInto(b, state), qPrintable("never got into " + state));
    QVERIFY(!b.system->safetyLatched());
    const std::size_t records = b.records.size();

    b.stop.raise(EStopSource::GazeIcon);
    b.tick();
    QCOMPARE(b.records.size(), records + 1);
    const TelemetryRecord& r = b.last();
    QVERIFY2(allZero(r.charge_uC), qPrintable(describe(r)));
    QCOMPARE(r.brakes_locked, (BrakeArray{true, true, true}));
    QVERIFY(allZero(b.patient->appliedCharge()));  // the stimulator got (and acknowledged) the zeros
    QVERIFY(b.system->safetyLatched());
    QVERIFY(b.eventThisTick(EventKind::EmergencyStop, "gaze icon"));
    QCOMPARE(int(b.system->taskState()), int(TaskState::EmergencyStopped));
    QCOMPARE(int(b.system->question()), int(Question::None));

    // It stays safe: nothing stimulates and nothing is released while latched, whatever the user selects.
    b.answerStart = b.answerConfirm = b.answerGoStop = b.answerHand = true;
    for (int i = 0; i < 50; ++i) {
      b.tick();
      QVERIFY2(allZero(b.last().charge_uC), qPrintable(describe(b.last())));
      QCOMPARE(b.last().brakes_locked, (BrakeArray{true, true, true}));
    }
    QCOMPARE(int(b.system->taskState()), int(TaskState::EmergencyStopped));
    QVERIFY(b.system->safetyLatched());
  }

  // Faults injected in the patient while the shoulder is being controlled (brake released, charge on).
  // Allowance: NaN or out-of-range angles are caught in the same tick; a frame without fresh valid angles
  // after sensor_stale_after_s (0.2 s = 5 ticks, so by the 6th); missed acknowledgements after
  // max_missed_acks (2) consecutive misses, i.e. the 3rd tick after the first unacknowledged send.
  void sensorAndStimulatorFaultsEndInTheSafeState_data() {
    QTest::addColumn<QByteArray>("fault");
    QTest::addColumn<int>("allowedTicks");
    QTest::addColumn<QByteArray>("detail");
    QTest::newRow("NaN shoulder angle") << QByteArray("nan active") << 1 << QByteArray("theta_u angle");
    QTest::newRow("NaN elbow angle (locked joint)")
        << QByteArray("nan locked") << 1 << QByteArray("theta_f angle");
    QTest::newRow("encoders invalid") << QByteArray("invalid") << 6 << QByteArray("stale");
    QTest::newRow("encoders frozen") << QByteArray("freeze") << 6 << QByteArray("stale");
    QTest::newRow("stimulator not acknowledging") << QByteArray("no ack") << 4 << QByteArray("acks");
  }
  void sensorAndStimulatorFaultsEndInTheSafeState() {
    QFETCH(QByteArray, fault);
    QFETCH(int, allowedTicks);
    QFETCH(QByteArray, detail);
    Bench b;
    makeBench(b);
    QVERIFY(b.ok());
    QVERIFY(driveInto(b, "active"));
    QCOMPARE(b.last().active_joint, 0);
    for (int i = 0; i < 10; ++i) {  // well into the activation
      b.tick();
    }
    QVERIFY(b.stimulating());
    QVERIFY(!b.system->safetyLatched());

    sim::FaultInjection faults;
    faults.nan_angle[0] = fault == "nan active";
    faults.nan_angle[2] = fault == "nan locked";
    faults.encoders_invalid = fault == "invalid";
    faults.freeze_encoders = fault == "freeze";
    faults.stimulator_no_ack = fault == "no ack";
    b.patient->setFaults(faults);
    const double shoulderBefore = b.patient->trueAngles()[0];

    int latchedAfter = -1;
    bool sawFault = false;
    for (int i = 1; i <= 25 && latchedAfter < 0; ++i) {
      b.tick();
      sawFault = sawFault || b.eventThisTick(EventKind::SafetyFault, detail.constData());
      if (b.system->safetyLatched()) {
        latchedAfter = i;
      }
    }
    QVERIFY2(latchedAfter >= 1 && latchedAfter <= allowedTicks,
             qPrintable(QString("latched after %1 ticks (-1: not within 1 s); meanwhile the shoulder moved "
                                "%2 deg with %3 uC on the medial deltoid")
                            .arg(latchedAfter)
                            .arg((b.patient->trueAngles()[0] - shoulderBefore) / motion::kDeg)
                            .arg(b.last().charge_uC[index(Muscle::DeltoidMedial)])));
    QVERIFY(sawFault);
    const TelemetryRecord& r = b.last();
    QVERIFY2(allZero(r.charge_uC), qPrintable(describe(r)));
    QCOMPARE(r.brakes_locked, (BrakeArray{true, true, true}));
    QCOMPARE(int(b.system->taskState()), int(TaskState::EmergencyStopped));
    QCOMPARE(b.movements.back().outcome, motion::MovementOutcome::Aborted);
    // What the muscles actually get, a few ticks later.
    for (int i = 0; i < 3; ++i) {
      b.tick();
    }
    QVERIFY2(allZero(b.patient->appliedCharge()),
             qPrintable(QString("applied %1 uC on the medial deltoid")
                            .arg(b.patient->appliedCharge()[index(Muscle::DeltoidMedial)])));
  }
};

QTEST_GUILESS_MAIN(TstArmSystemSafety)
#include "tst_arm_system_safety.moc"
