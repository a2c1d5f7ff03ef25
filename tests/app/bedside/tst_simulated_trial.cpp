// The whole chain on the virtual patient: set-up (thresholds, 12 poses, step response, teach-in), then the
// drinking task through the ArmSystem tick, and the safety guarantees that must hold in every tick.
#include "app/backends/simulated_backends.h"
#include "app/bedside/simulated_setup.h"
#include "app/bedside/headless_trial.h"
#include "app/task_files/task_library.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/runtime/virtual_clock_runner.h"

#include <QtTest>

using namespace reachstim;

class TstSimulatedTrial : public QObject {
  Q_OBJECT
  std::unique_ptr<sim::VirtualPatient> patient_;
  bedside::SetupResult setup_;
  tasks::TaskDefinition drinking_;

 private slots:
  void initTestCase() {
    auto subject = sim::subjectPreset("S1");
    QVERIFY(subject.ok());
    auto created = sim::VirtualPatient::create(*subject);
    QVERIFY2(created.ok(), created.ok() ? "" : created.error().c_str());
    patient_ = std::move(created.value());
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(*patient_));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    setup_ = *setup;
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY(task.ok());
    drinking_ = *task;
  }

  void setupFindsTheSubjectsTruth() {
    const auto& truth = patient_->subject();
    // The medial deltoid's visible onset needs the muscle to beat friction and the residual gravity of the
    // pose: above the first recruited fibres and the friction-only onset, below the tolerated maximum.
    const double dm = muscle(setup_.stimulation, Muscle::DeltoidMedial).threshold_uC;
    QVERIFY(dm >= truth.motion_threshold_uC[index(Muscle::DeltoidMedial)]);
    QVERIFY(dm < truth.max_tolerated_uC[index(Muscle::DeltoidMedial)]);
    for (Muscle m : kAllMuscles) {
      QVERIFY(muscle(setup_.stimulation, m).max_uC <= truth.max_tolerated_uC[index(m)] + 0.05);
    }
    QVERIFY(std::abs(setup_.kinematics.params.arm.l_u - truth.upper_arm_length_m) < 0.01);
    QVERIFY(std::abs(setup_.kinematics.params.arm.l_f - truth.forearm_length_m) < 0.01);
    QVERIFY(setup_.kinematics.rms_m > 0.001 && setup_.kinematics.rms_m < 0.025);
    QVERIFY(setup_.shoulder.fit.model.delay >= 5 && setup_.shoulder.fit.model.delay <= 7);
    QVERIFY(setup_.shoulder.fit.fit_percent > 70.0);
    QCOMPARE(setup_.poses.size(), size_t(12));
  }

  void drinkingTrialCompletesWithinTheCalibratedBounds() {
    bedside::HeadlessTrialOptions options;
    std::array<double, 2> intensities{0, 0};
    auto trial = bedside::runHeadlessTrial(backends::simulatedBackends(*patient_), setup_, drinking_,
                                            options, intensities);
    QVERIFY2(trial.ok(), trial.ok() ? "" : trial.error().c_str());
    QCOMPARE(int(trial->outcome), int(trials::TrialOutcome::Completed));
    QStringList names;
    for (const auto& m : trial->movements) {
      names << QString::fromStdString(m.name);
    }
    QCOMPARE(names, (QStringList{"above_object", "object", "lift", "mouth", "above_table", "place", "retract",
                                 "rest"}));
    // One telemetry record per 40 ms tick, none lost.
    for (std::size_t i = 1; i < trial->samples.size(); ++i) {
      QVERIFY(std::abs(trial->samples[i].time_s - trial->samples[i - 1].time_s - kSamplePeriod) < 1e-9);
    }
    // Every charge within the calibrated maximum; at most one joint released at a time; a released brake
    // only while that joint is being controlled.
    for (const auto& s : trial->samples) {
      int released = 0;
      for (Muscle m : kAllMuscles) {
        QVERIFY(s.charge_uC[index(m)] >= 0.0);
        QVERIFY(s.charge_uC[index(m)] <= muscle(setup_.stimulation, m).max_uC + 1e-9);
      }
      for (std::size_t j = 0; j < kJointCount; ++j) {
        if (!s.brakes_locked[j]) {
          ++released;
          QCOMPARE(s.active_joint, static_cast<int>(j));
        }
      }
      QVERIFY(released <= 1);
    }
    // The reached positions in the report are the calibrated FK of the recorded angles at end_s.
    for (const auto& m : trial->movements) {
      const auto it =
          std::find_if(trial->samples.begin(), trial->samples.end(),
                       [&](const TelemetryRecord& s) { return std::abs(s.time_s - m.end_s) < 1e-9; });
      QVERIFY(it != trial->samples.end());
      const Eigen::Vector3d fk = forwardKinematics(
          setup_.kinematics.params.arm, Eigen::Vector3d(it->angles[0], it->angles[1], it->angles[2]));
      QVERIFY((fk - m.exo_g).norm() < 1e-9);
      QVERIFY(m.active_s <= m.end_s - m.start_s + 1e-9);
    }
  }

  void everyShippedTaskCompletes_data() {
    QTest::addColumn<QString>("task");
    for (const char* t : {"alarm_button", "touch_body_spot", "move_object"}) {
      QTest::newRow(t) << QString(t);
    }
  }
  void everyShippedTaskCompletes() {
    QFETCH(QString, task);
    auto definition = task_files::loadTaskResource(task);
    QVERIFY(definition.ok());
    int moves = 0;
    for (const auto& step : definition->steps) {
      moves += step.kind == tasks::StepKind::Move ? 1 : 0;
    }
    bedside::HeadlessTrialOptions options;
    std::array<double, 2> intensities{0, 0};
    auto trial = bedside::runHeadlessTrial(backends::simulatedBackends(*patient_), setup_, *definition,
                                            options, intensities);
    QVERIFY2(trial.ok(), trial.ok() ? "" : trial.error().c_str());
    QCOMPARE(int(trial->outcome), int(trials::TrialOutcome::Completed));
    QCOMPARE(int(trial->movements.size()), moves);
  }

  void emergencyStopZeroesChargeAndLocksBrakesInTheSameTick() {
    // Stop in the middle of a movement: the first record after the stop must show zero charge, all locked.
    auto setup = bedside::armSystemSetup(setup_, true);
    EmergencyStop stop;
    bedside::ArmSystem system(*patient_, *patient_, *patient_, stop, setup);
    QVERIFY(system.load(drinking_, bedside::taskContextFor(&*patient_, setup_, drinking_, 7)).ok());
    VirtualClockRunner runner;  // 40 ms ticks
    bool stimulating = false;
    TelemetryRecord record;
    for (int tick = 0; tick < 2000 && !stimulating; ++tick) {
      runner.run(system, 1);
      patient_->advance(kSamplePeriod);
      if (system.question() == tasks::Question::Start ||
          system.question() == tasks::Question::ConfirmCancel) {
        system.post(tasks::Question::Start == system.question() ? bedside::TaskCommand::Start
                                                                : bedside::TaskCommand::AnswerGo);
      }
      while (system.telemetry().tryPop(record)) {
        stimulating = record.charge_uC[index(Muscle::DeltoidMedial)] > 0.5;
      }
    }
    QVERIFY(stimulating);
    stop.raise(EStopSource::GazeIcon);
    runner.run(system, 1);
    QVERIFY(system.telemetry().tryPop(record));
    for (double q : record.charge_uC) {
      QCOMPARE(q, 0.0);
    }
    QCOMPARE(record.brakes_locked, (BrakeArray{true, true, true}));
    QCOMPARE(int(system.taskState()), int(tasks::TaskState::EmergencyStopped));
    QVERIFY(system.safetyLatched());
  }
};

QTEST_GUILESS_MAIN(TstSimulatedTrial)
#include "tst_simulated_trial.moc"
