// The arm never falls (docs/SAFETY.md): after a stop, no joint whose brake works moves more than 5 deg in
// the 2 s after it. Stops at sampled moments of each set-up phase and of a drinking trial on S1-S5, through
// the arm-drop probe (tools/arm_drop: the headless set-up and trial, stopped by the supervisor's same-tick
// path), and the GUI wizard's threshold ramp (ThresholdActivity under the ActivityLoop) stopped by the
// emergency-stop button once its brake holds the lifted arm.
#include "app/backends/simulated_backends.h"
#include "app/bedside/activity_loop.h"
#include "app/bedside/setup_activities.h"
#include "app/bedside/simulated_setup.h"
#include "app/bedside/threshold_poses.h"
#include "app/task_files/task_library.h"
#include "tools/arm_drop/arm_drop_probe.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

using namespace reachstim;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kAllowed_rad = 5.0 * kDeg;
// S1 with its shoulder brake worn to 3 Nm (5 Nm new) and a teach-in pose 100 deg high: there the still
// arm's load is above that brake, so the locked shoulder slides (at 3.5 Nm, or at the real mouth pose even
// with 1 Nm, it held).
constexpr double kWornShoulderBrake_Nm = 3.0;
constexpr JointArray kTooHigh{100 * kDeg, 30 * kDeg, 90 * kDeg};

double largest(const JointArray& moved) {
  return *std::max_element(moved.begin(), moved.end());
}

// A wizard activity on its own virtual patient, ticked under the ActivityLoop on the virtual clock as the
// GUI's tick thread runs it; `status` is what it published last.
template <class WizardActivity>
struct WizardRun {
  std::unique_ptr<sim::VirtualPatient> patient;
  EmergencyStop stop;
  std::optional<WizardActivity> activity;
  std::optional<bedside::ActivityLoop> loop;
  bedside::ActivityStatus status;
  std::uint64_t tickIndex = 0;

  bool start(const sim::SubjectParams& subject) {
    auto created = sim::VirtualPatient::create(subject);
    if (!created) {
      return false;
    }
    patient = std::move(created.value());
    activity.emplace(backends::simulatedBackends(*patient), stop, bedside::setupSafetyLimits(40.0));
    loop.emplace(patient.get(), true);
    return loop->submit(&*activity);
  }
  bool post(const Command& command) { return activity->post(command); }
  void tick() {
    TickContext c;
    c.index = tickIndex++;
    c.now_s = c.scheduled_s = static_cast<double>(c.index) * kSamplePeriod;
    loop->tick(c);
    TelemetryRecord records[4];
    activity->drainTelemetry(records, 4);
    activity->takeStatus(&status);
  }
};

sim::SubjectParams wornShoulderBrake() {
  sim::SubjectParams s = *sim::subjectPreset("S1");
  s.brake_holding_Nm[index(Joint::ShoulderElevation)] = kWornShoulderBrake_Nm;
  return s;
}

}  // namespace

class TstArmNeverFalls : public QObject {
  Q_OBJECT
  tasks::TaskDefinition task_;
  std::map<QByteArray, std::vector<armdrop::PhaseSpan>> phases_;

  static void subjects() {
    QTest::addColumn<QByteArray>("subject");
    for (const char* s : {"S1", "S2", "S3", "S4", "S5"}) {
      QTest::newRow(s) << QByteArray(s);
    }
  }

  // The largest movement of any joint after stops at `perPhase` moments of each phase `wanted` accepts.
  template <class Wanted>
  QString worstOver(const QByteArray& subject, int perPhase, Wanted wanted, double* worst) {
    *worst = 0.0;
    QString where;
    for (const armdrop::PhaseSpan& phase : phases_[subject]) {
      if (!wanted(phase.name) || phase.end_s <= phase.start_s) {
        continue;
      }
      for (int k = 0; k < perPhase; ++k) {
        const double t = phase.start_s + (k + 0.5) * (phase.end_s - phase.start_s) / perPhase;
        auto outcome = armdrop::stopAt(subject.toStdString(), task_, t);
        if (!outcome) {
          return QString::fromStdString(outcome.error());
        }
        if (outcome->stopped && largest(outcome->moved_rad) > *worst) {
          *worst = largest(outcome->moved_rad);
          where = QString("%1 deg after a stop at %2 s (%3)")
                      .arg(*worst / kDeg, 0, 'f', 1)
                      .arg(outcome->stop_s, 0, 'f', 2)
                      .arg(QString::fromStdString(phase.name));
        }
      }
    }
    return where;
  }

 private slots:
  void initTestCase() {
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY2(task, task ? "" : task.error().c_str());
    task_ = *task;
    for (const char* s : {"S1", "S2", "S3", "S4", "S5"}) {
      auto phases = armdrop::referencePhases(s, task_);
      QVERIFY2(phases, phases ? "" : phases.error().c_str());
      phases_[s] = *phases;
    }
  }

  // The threshold ramps: each joint is locked once it has moved 15 deg (or nears its range), and a muscle
  // that pushes its locked joint through the brake ends its ramp there, so a stop finds the arm held.
  void thresholdRampsNeverThrowTheArm_data() { subjects(); }
  void thresholdRampsNeverThrowTheArm() {
    QFETCH(QByteArray, subject);
    double worst = 0.0;
    const QString where = worstOver(
        subject, 4, [](const std::string& n) { return n.rfind("thresholds", 0) == 0; }, &worst);
    QVERIFY2(worst > 0.0, qPrintable("no threshold stop measured: " + where));
    QVERIFY2(worst <= kAllowed_rad, qPrintable(where));
  }

  // The rest of the set-up and the trial: two moments per phase (S3's worn shoulder brake included, since
  // the calibration poses stay below kCalibrationMaxElevation_deg).
  void otherPhasesHoldTheArm_data() { subjects(); }
  void otherPhasesHoldTheArm() {
    QFETCH(QByteArray, subject);
    double worst = 0.0;
    const QString where = worstOver(
        subject, 2, [](const std::string& n) { return n.rfind("thresholds", 0) != 0; }, &worst);
    QVERIFY2(worst > 0.0, qPrintable("no stop measured: " + where));
    QVERIFY2(worst <= kAllowed_rad, qPrintable(where));
  }

  // A teach-in pose the brakes cannot hold (S1 with a worn shoulder brake) is reported in the headless
  // set-up's error, and the arm is taken back, not dropped: the supervisor never had to stop a 10 deg slide,
  // and the arm ends at rest in the hands.
  void headlessTeachInSaysAPoseCannotBeHeld() {
    auto created = sim::VirtualPatient::create(wornShoulderBrake());
    QVERIFY(created);
    sim::VirtualPatient& patient = **created;
    bedside::SimulatedSetupOptions options;
    options.mouth = kTooHigh;
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(patient), options);
    QVERIFY(!setup);
    const std::string& error = setup.error();
    QVERIFY2(error.find("teach-in: the brakes cannot hold the arm at the mouth pose: the shoulder "
                        "elevation slid") != std::string::npos,
             error.c_str());
    QVERIFY2(error.find("safety stop") == std::string::npos, error.c_str());
    const JointArray q = patient.trueAngles();
    const JointArray rest = options.rest;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      QVERIFY2(std::abs(q[j] - rest[j]) < 3 * kDeg,
               qPrintable(QString("joint %1 at %2 rad").arg(j).arg(q[j])));
    }
  }

  // The wizard's teach-in page, the same check: the pose is not taught, the status says which joint slid how
  // far, the simulated hands take the arm where it was caught and keep it there (still guiding or holding),
  // and it moves less than a stop may.
  void wizardTeachInSaysAPoseCannotBeHeld() {
    WizardRun<bedside::TeachActivity> run;
    QVERIFY(run.start(wornShoulderBrake()));
    sim::VirtualPatient& patient = *run.patient;
    bedside::ActivityStatus& status = run.status;
    const auto tick = [&] { run.tick(); };
    QVERIFY(run.post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1, kTooHigh)));
    tick();
    for (int i = 0; i < 1000 && status.hands != bedside::HandsState::Off; ++i) {
      tick();
    }
    QCOMPARE(status.hands, bedside::HandsState::Off);
    const double letGo = patient.trueAngles()[index(Joint::ShoulderElevation)];
    QVERIFY(run.post(bedside::makeCommand(bedside::SetupCommand::Teach, bedside::kTeachMouth)));
    tick();
    for (int i = 0; i < 100 && status.teach.teaching >= 0; ++i) {
      tick();
    }
    const auto mouthIndex = static_cast<std::size_t>(bedside::kTeachMouth);
    QCOMPARE(status.teach.teaching, -1);
    QVERIFY(status.teach.cannot_hold[mouthIndex]);
    QVERIFY(!status.teach.taught[mouthIndex]);
    QCOMPARE(status.teach.slid_joint[mouthIndex], Joint::ShoulderElevation);
    QVERIFY2(status.teach.slid_rad[mouthIndex] > 2 * kDeg && status.teach.slid_rad[mouthIndex] < 3 * kDeg,
             qPrintable(QString::number(status.teach.slid_rad[mouthIndex] / kDeg)));
    double moved = 0.0;
    for (int i = 0; i < 50; ++i) {  // 2 s
      tick();
      moved = std::max(moved, std::abs(patient.trueAngles()[index(Joint::ShoulderElevation)] - letGo));
    }
    QVERIFY(status.hands == bedside::HandsState::Guiding || status.hands == bedside::HandsState::Holding);
    QVERIFY(!status.latched);
    QVERIFY2(moved <= kAllowed_rad, qPrintable(QString("moved %1 deg").arg(moved / kDeg)));
  }

  // The wizard's threshold page: the medial deltoid's ramp lifts the free shoulder; once the brake holds
  // it the ramp goes on, and the emergency-stop button then leaves the arm where it is.
  void wizardRampThenEmergencyStopKeepsTheShoulder_data() { subjects(); }
  void wizardRampThenEmergencyStopKeepsTheShoulder() {
    QFETCH(QByteArray, subject);
    auto preset = sim::subjectPreset(subject.toStdString());
    QVERIFY(preset);
    WizardRun<bedside::ThresholdActivity> run;
    QVERIFY(run.start(*preset));
    sim::VirtualPatient& patient = *run.patient;
    bedside::ActivityStatus& status = run.status;
    const auto tick = [&] { run.tick(); };
    const Muscle dm = Muscle::DeltoidMedial;
    QVERIFY(run.post(bedside::makeCommand(bedside::SetupCommand::PlaceArm, 1, bedside::thresholdPose(dm))));
    tick();
    for (int i = 0; i < 500 && status.hands != bedside::HandsState::Off; ++i) {
      tick();
    }
    QCOMPARE(status.hands, bedside::HandsState::Off);
    const double start = patient.trueAngles()[index(Joint::ShoulderElevation)];
    QVERIFY(run.post(bedside::makeCommand(bedside::SetupCommand::StartMuscle, int(index(dm)))));
    tick();
    QCOMPARE(status.thresholds.state, int(setup::ThresholdProcedure::State::Ramping));
    int heldFor = 0;
    for (int i = 0; i < 1500 && heldFor < 25 &&
                    status.thresholds.state == int(setup::ThresholdProcedure::State::Ramping);
         ++i) {
      tick();
      heldFor += status.thresholds.holding ? 1 : 0;
    }
    QVERIFY2(heldFor >= 25 || status.thresholds.maximum_found[index(dm)],
             "the ramp never locked the shoulder and did not end");
    const double before = patient.trueAngles()[index(Joint::ShoulderElevation)];
    // 15 deg to see the contraction, plus the stopping distance of the engaging brake and its slip limit.
    QVERIFY2(before - start < 22 * kDeg, qPrintable(QString("lifted %1 deg").arg((before - start) / kDeg)));
    run.stop.raise(EStopSource::Button);
    double moved = 0.0;
    for (int i = 0; i < 50; ++i) {
      tick();
      moved = std::max(moved, std::abs(patient.trueAngles()[index(Joint::ShoulderElevation)] - before));
    }
    QVERIFY(status.latched);
    QVERIFY2(moved <= kAllowed_rad, qPrintable(QString("moved %1 deg after the stop").arg(moved / kDeg)));
  }
};

QTEST_GUILESS_MAIN(TstArmNeverFalls)
#include "tst_arm_never_falls.moc"
