// The stimulated muscles: recruitment between threshold and saturation, the device's 63.5 uC limit,
// the pure delay before any torque, and fatigue under sustained stimulation with recovery at rest.
#include "devices/sim/muscle_channel.h"
#include "sim_test_support.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

namespace {

// An isometric patient: everything locked at a mid pose.
std::unique_ptr<VirtualPatient> isometric(const SubjectParams& s) {
  auto vp = makePatient(s);
  if (vp) {
    vp->setPose({90 * kDeg, 0.0, 80 * kDeg});  // high enough that the brake holds the deltoid
  }
  return vp;
}

}  // namespace

class TstSimMuscles : public QObject {
  Q_OBJECT
 private slots:
  void recruitmentIsASmoothClamp() {
    QCOMPARE(recruitmentCurve(-0.5), 0.0);
    QCOMPARE(recruitmentCurve(0.0), 0.0);
    QCOMPARE(recruitmentCurve(0.5), 0.5);
    QCOMPARE(recruitmentCurve(1.0), 1.0);
    QCOMPARE(recruitmentCurve(3.0), 1.0);
    QVERIFY(recruitmentCurve(0.2) < recruitmentCurve(0.21));
  }

  void torqueGrowsBetweenThresholdAndSaturation() {
    // One channel alone at a fixed angle (in the patient the joints would move).
    const SubjectParams s = preset("S1");
    for (Muscle m : kAllMuscles) {
      const MuscleParams& p = s.muscles[index(m)];
      const auto settled = [&](double fraction_of_span) {
        MuscleChannel channel;
        channel.configure(p, 0.1, 0.06, 0.06, 0.004);
        const double charge = p.recruitment_threshold_uC +
                              fraction_of_span * (p.recruitment_saturation_uC - p.recruitment_threshold_uC);
        channel.command(0.0, charge);
        for (int k = 1; k <= 500; ++k) {
          channel.step(0.004 * k, p.optimum_angle_rad, 0.0);
        }
        return channel.torque();
      };
      QCOMPARE(settled(-0.05), 0.0);
      const double low = settled(0.3), high = settled(0.7), full = settled(1.0), beyond = settled(2.0);
      QVERIFY2(0.0 < low && low < high && high < full, name(m).data());
      QCOMPARE(beyond, full);           // saturated
      QVERIFY(full < p.max_torque_Nm);  // a little fatigue after 2 s
      QVERIFY(full > 0.95 * p.max_torque_Nm);
    }
  }

  void chargesAreClampedToTheDevice() {
    auto vp = isometric(preset("S2"));
    QVERIFY(vp);
    QVERIFY(vp->send({100.0, -3.0, std::nan(""), 63.0}));
    const MuscleArray out = vp->appliedCharge();
    QCOMPARE(out[0], kMaxDeviceCharge_uC);
    QCOMPARE(kMaxDeviceCharge_uC, 63.5);
    QCOMPARE(out[1], 0.0);
    QCOMPARE(out[2], 0.0);
    QCOMPARE(out[3], 63.0);
  }

  void nothingMovesBeforeTheDelay() {
    for (const SubjectParams& s : cohortS1toS5()) {
      auto vp = isometric(s);
      QVERIFY(vp);
      const Muscle dm = Muscle::DeltoidMedial;
      const double delay = s.stimulator_latency_s + s.pure_delay_s;
      vp->send(only(dm, s.max_tolerated_uC[index(dm)]));
      vp->advance(delay - 0.008);
      QCOMPARE(vp->muscleTorque(dm), 0.0);
      vp->advance(0.012);
      QVERIFY(vp->muscleTorque(dm) > 0.0);
      // Two lags: after one more lag time the torque is still well below its final value.
      vp->advance(s.activation_tau1_s);
      const double early = vp->muscleTorque(dm);
      vp->advance(1.0);
      QVERIFY2(early < 0.5 * vp->muscleTorque(dm), s.name.c_str());
    }
  }

  void sustainedStimulationFatiguesAndRestRecovers() {
    for (const SubjectParams& s : cohortS1toS5()) {
      auto vp = isometric(s);
      QVERIFY(vp);
      const Muscle dm = Muscle::DeltoidMedial;
      const double charge = s.max_tolerated_uC[index(dm)];
      runTicks(*vp, only(dm, charge), 2.0);
      const double fresh = vp->muscleTorque(dm);
      runTicks(*vp, only(dm, charge), 88.0);
      const double tired = vp->muscleTorque(dm);
      const double tired_fitness = vp->fitness(dm);
      runTicks(*vp, {}, 120.0);  // rest
      const double rested_fitness = vp->fitness(dm);
      runTicks(*vp, only(dm, charge), 2.0);
      const double again = vp->muscleTorque(dm);
      qInfo(
          "%s: %.2f Nm fresh, %.2f Nm after 90 s (-%.0f %%), %.2f Nm after 120 s rest; fitness %.2f -> %.2f",
          s.name.c_str(), fresh, tired, 100 * (1 - tired / fresh), again, tired_fitness, rested_fitness);
      QVERIFY2(tired < 0.85 * fresh, s.name.c_str());  // loses torque over tens of seconds
      // Recovery time constants are 120-240 s: two minutes of rest win back at least 30 % of the loss.
      QVERIFY2(again > tired + 0.3 * (fresh - tired), s.name.c_str());
      QVERIFY(rested_fitness > tired_fitness);
    }
  }
};

QTEST_GUILESS_MAIN(TstSimMuscles)
#include "tst_sim_muscles.moc"
