// The fatigue watch (engine/motion/fatigue_watch.h): the model's predictor is exact on data the model
// made, and on the virtual patient (S1) a movement repeated on a fresh arm raises no warning while the same
// movement after the muscles were tired does.
#include "engine/motion/fatigue_watch.h"
#include "tests/engine/motion/patient_bench.h"

#include <QtTest>

#include <cmath>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::calibrate;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::freshPatient;
using reachstim::motion_test::holdLocked;
using reachstim::motion_test::placeAt;

class TstFatigueWatch : public QObject {
  Q_OBJECT
  CalibratedSubject s1_;

  // The hand raised from the rest pose (every joint moves), watched tick by tick.
  // `baseline`: what the movement needed the first time (carried in and out).
  FatigueVerdict watchedMovement(sim::VirtualPatient& patient, FatigueBaseline& baseline) {
    FatigueWatch watch;
    const auto& c = s1_.calibration;
    const FatigueWatchConfig config;
    watch.configure(c.stimulation, c.shoulder.fit.model,
                    predictionErrorRms(c.shoulder.fit.model, config.prediction_horizon_samples,
                                       c.step_charges, c.step_angles),
                    config);
    watch.setBaseline(baseline);
    SequentialMover mover;
    mover.configure(motion_test::moverSetup(s1_, true));
    const auto& biceps = muscle(c.stimulation, Muscle::Biceps);
    mover.setStoredIntensities(muscle(c.stimulation, Muscle::DeltoidMedial).threshold_uC,
                               0.5 * (biceps.threshold_uC + biceps.max_uC));
    const JointArray start{0.26, 0.0, 1.2};
    placeAt(patient, start);
    mover.setStoredReferences(start);
    mover.start(MovementCommand::toAngles({0.8, 0.5, 1.7}), patient.read().angles);
    for (int i = 0; i < 6000 && mover.busy(); ++i) {
      const ExoskeletonReading reading = patient.read();
      const MoverTick tick = mover.step(reading.angles);
      watch.sample(tick.command.charge_uC, reading.angles[0],
                   tick.active_joint == 0 && tick.phase == JointPhase::Active);
      patient.send(tick.command.charge_uC);
      patient.setBrakes(tick.command.brakes_lock);
      patient.advance(kSamplePeriod);
    }
    const FatigueVerdict verdict = watch.endMovement(0);
    baseline = watch.baseline();
    return verdict;
  }

  static QString describe(const FatigueVerdict& v) {
    QString text = "headroom (growth)";
    for (Muscle m : kAllMuscles) {
      text += QString(" %1 %2 (%3)")
                  .arg(QString::fromUtf8(name(m).data()))
                  .arg(v.headroom[index(m)], 0, 'f', 2)
                  .arg(v.growth[index(m)], 0, 'f', 2);
    }
    return text + QString(", shoulder error ratio %1").arg(v.error_ratio, 0, 'f', 2);
  }

 private slots:
  void initTestCase() {
    s1_ = calibrate("S1");
    QVERIFY(s1_.patient);
    QVERIFY(s1_.calibration.step_charges.size() > 100);
  }

  void thePredictorIsExactOnTheModelsOwnData() {
    identification::ArxModel m{0.01, -1.5, 0.6, 6};
    std::vector<double> u(200, 2.0), y(200, 0.3);
    for (std::size_t k = 100; k < u.size(); ++k) {
      u[k] = 5.0;
    }
    for (std::size_t k = 2; k < y.size(); ++k) {
      y[k] = -m.a1 * y[k - 1] - m.a2 * y[k - 2] + m.b0 * u[k - 6] + 0.03;  // with an operating-point offset
    }
    for (int horizon : {1, 10}) {
      QVERIFY(predictionErrorRms(m, horizon, u, y) < 1e-12);
    }
    y[150] += 0.01;
    QVERIFY(predictionErrorRms(m, 1, u, y) > 1e-4);
    QVERIFY(predictionErrorRms(m, 10, u, y) > 1e-4);
  }

  // The movement a second time after a minute's rest, as the repetitions of a task come: a fresh arm
  // needs about what it needed the first time.
  void aFreshArmRaisesNoWarning() {
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    FatigueBaseline baseline;
    const FatigueVerdict first = watchedMovement(*patient, baseline);
    holdLocked(*patient, 60.0);
    const FatigueVerdict again = watchedMovement(*patient, baseline);
    qInfo("fresh: %s; again: %s", qPrintable(describe(first)), qPrintable(describe(again)));
    QVERIFY2(!first.warning() && !again.warning(), qPrintable(describe(again)));
    QVERIFY(again.error_ratio > 0.0);  // the shoulder ran long enough to be judged
  }

  void aTiredArmRaisesAWarning() {
    const auto patient = freshPatient(s1_);
    QVERIFY(patient);
    FatigueBaseline baseline;
    QVERIFY(!watchedMovement(*patient, baseline).warning());
    // Four minutes at each muscle's comfort limit with the brakes locked tire every muscle (two were enough
    // before the spring and band carried more of the arm: the deltoid then needs less of its range).
    MuscleArray tiring{};
    for (Muscle m : kAllMuscles) {
      tiring[index(m)] = muscle(s1_.calibration.stimulation, m).max_uC;
    }
    for (int i = 0; i < 6000; ++i) {
      patient->send(tiring);
      patient->setBrakes({true, true, true});
      patient->advance(kSamplePeriod);
    }
    QVERIFY(patient->fitness(Muscle::DeltoidMedial) < 0.6);
    const FatigueVerdict v = watchedMovement(*patient, baseline);
    qInfo("tired: %s", qPrintable(describe(v)));
    QVERIFY2(v.warning(), qPrintable(describe(v)));
  }
};

QTEST_GUILESS_MAIN(TstFatigueWatch)
#include "tst_fatigue_watch.moc"
