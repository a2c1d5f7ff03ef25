// The paper's shoulder identification (section 2.5.2) run on every simulated subject: a medial
// deltoid step from v_th + 0.2 (v_max - v_th) to v_th + 0.8 (v_max - v_th) at 25 Hz with the elevation
// brake released and the others locked, identified with the engine's ARX instrumental-variable method.
// The paper observed a six-sample delay; every subject must come out at 5-7 with a good fit.
#include "engine/identification/arx_identification.h"
#include "sim_test_support.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

namespace {

struct StepRecord {
  std::vector<double> charge_uC, theta_u_rad;
  double max_rotation_drift_rad = 0.0;
};

// 2 s with the brakes locked at the low charge (activation settles), 6 s with the elevation brake
// released (the arm settles at the low charge), then the 6 s recording with the step after 1 s.
StepRecord recordStep(const SubjectParams& s) {
  StepRecord rec;
  auto vp = makePatient(s);
  if (!vp) {
    return rec;
  }
  const Muscle dm = Muscle::DeltoidMedial;
  const double v_th = s.motion_threshold_uC[index(dm)], v_max = s.max_tolerated_uC[index(dm)];
  const double low = v_th + 0.2 * (v_max - v_th), high = v_th + 0.8 * (v_max - v_th);
  vp->setPose({20 * kDeg, 0.0, 30 * kDeg});
  runTicks(*vp, only(dm, low), 2.0);
  vp->setBrakes({false, true, true});
  runTicks(*vp, only(dm, low), 6.0);
  const double rotation0 = vp->trueAngles()[index(Joint::ShoulderRotation)];
  for (int k = 0; k < 150; ++k) {
    const double charge = k < 25 ? low : high;
    const ExoskeletonReading r = vp->read();  // the sample at tick k, before its command
    rec.charge_uC.push_back(charge);
    rec.theta_u_rad.push_back(r.angles[index(Joint::ShoulderElevation)]);
    vp->send(only(dm, charge));
    vp->advance(kSamplePeriod);
    rec.max_rotation_drift_rad = std::max(
        rec.max_rotation_drift_rad, std::abs(vp->trueAngles()[index(Joint::ShoulderRotation)] - rotation0));
  }
  return rec;
}

}  // namespace

class TstSimStepIdentification : public QObject {
  Q_OBJECT
 private slots:
  void identifiedDelayIsFiveToSevenSamples_data() {
    QTest::addColumn<QString>("subject");
    for (const char* s : {"S1", "S2", "S3", "S4", "S5"}) {
      QTest::newRow(s) << QString(s);
    }
  }
  void identifiedDelayIsFiveToSevenSamples() {
    QFETCH(QString, subject);
    const StepRecord rec = recordStep(preset(qPrintable(subject)));
    QCOMPARE(rec.theta_u_rad.size(), std::size_t(150));
    const double rise = rec.theta_u_rad.back() - rec.theta_u_rad.front();
    QVERIFY2(rise > 20 * kDeg, qPrintable(QString("the step moved the arm only %1 deg").arg(rise / kDeg)));
    // The horizontal brake held: the recording is a single-joint experiment, as in the paper.
    QVERIFY(rec.max_rotation_drift_rad < 0.1 * kDeg);

    int best_delay = -1;
    double best_fit = -1e9;
    QString fits;
    for (int delay = 3; delay <= 9; ++delay) {
      auto fit = identification::identifyArxIv(rec.charge_uC, rec.theta_u_rad, delay);
      QVERIFY2(fit.ok(), fit.error().c_str());
      fits += QString(" d%1 %2").arg(delay).arg(fit->fit_percent, 0, 'f', 1);
      if (fit->fit_percent > best_fit) {
        best_fit = fit->fit_percent;
        best_delay = delay;
      }
    }
    qInfo("%s: %.1f -> %.1f deg; fits:%s -> delay %d, fit %.1f %%", qPrintable(subject),
          rec.theta_u_rad.front() / kDeg, rec.theta_u_rad.back() / kDeg, qPrintable(fits), best_delay,
          best_fit);
    QVERIFY2(best_delay >= 5 && best_delay <= 7, qPrintable(QString("delay %1").arg(best_delay)));
    QVERIFY2(best_fit > 70.0, qPrintable(QString("fit %1").arg(best_fit)));
  }
};

QTEST_GUILESS_MAIN(TstSimStepIdentification)
#include "tst_sim_step_identification.moc"
