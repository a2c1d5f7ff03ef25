// The shoulder flexion/extension law of paper 2.5.2-2.5.3 on the virtual patient (S1, S3), the other two
// brakes locked: the pole-placement RST (designed from the step response identified on the patient,
// patient_bench.h) tracking the cosine reference must end with |error| < 1 deg for a reachable target and
// by saturation for one the maximum charge cannot lift, store its final intensity and start the next
// activation bumpless from it. The anti-windup check compares the RST's observer with its no-anti-windup
// mode, on an ARX plant with the subject's identified parameters and on the patient itself.
#include "engine/control/rst_controller.h"
#include "engine/motion/shoulder_law.h"
#include "tests/engine/motion/law_on_patient.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::ActivationRun;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::deg;
using reachstim::motion_test::LawSubjects;
using reachstim::motion_test::maxFrom;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runActivation;
using reachstim::motion_test::stim;

namespace {

// The subject's identified ARX model (paper eq. 7) as a plant: y(k) = -a1 y(k-1) - a2 y(k-2) +
// b0 (u(k-d) - u_op), in angle deviations from where it rests at the operating charge u_op.
class ArxPlant {
 public:
  ArxPlant(const identification::ArxModel& model, double uOp)
      : m_(model), uOp_(uOp), u_(static_cast<std::size_t>(model.delay) + 1, uOp) {}
  double angle() const { return y_[0]; }
  void apply(double u) {
    std::rotate(u_.rbegin(), u_.rbegin() + 1, u_.rend());
    u_[0] = u;
    const double y = -m_.a1 * y_[0] - m_.a2 * y_[1] + m_.b0 * (u_[static_cast<std::size_t>(m_.delay)] - uOp_);
    y_[1] = y_[0];
    y_[0] = y;
  }

 private:
  identification::ArxModel m_;
  double uOp_;
  std::vector<double> u_;  // index 0 newest
  double y_[2] = {0.0, 0.0};
};

int countRamp(const ActivationRun& run) {
  return static_cast<int>(std::count_if(run.ticks.begin(), run.ticks.end(),
                                        [](const JointTick& t) { return t.phase == JointPhase::RampUp; }));
}

double meanOfLastActive(const ActivationRun& run, int n) {
  double sum = 0.0;
  int count = 0;
  for (auto it = run.ticks.rbegin(); it != run.ticks.rend() && count < n; ++it) {
    if (it->phase == JointPhase::Active) {
      sum += it->signal;
      ++count;
    }
  }
  return count > 0 ? sum / count : std::nan("");
}

// A charge limit below the calibrated maximum: on the supported arm (docs/VIRTUAL_PATIENT.md section 4)
// the calibrated maximum lifts S1 and S3 to the top of the range, where no target lies beyond it.
double loweredLimit(const CalibratedSubject& s) {
  const auto& dm = stim(s, Muscle::DeltoidMedial);
  return dm.threshold_uC + 0.6 * (dm.max_uC - dm.threshold_uC);
}

void configureShoulder(ShoulderLaw& law, const CalibratedSubject& s, const MotionConfig& config,
                       double max_uC = 0.0) {
  law.configure(s.calibration.shoulder.design, stim(s, Muscle::DeltoidMedial).threshold_uC,
                max_uC > 0.0 ? max_uC : stim(s, Muscle::DeltoidMedial).max_uC, config);
  law.setStoredIntensity(stim(s, Muscle::DeltoidMedial).threshold_uC);  // as the first trial starts
}

}  // namespace

class TstShoulderLawOnPatient : public QObject {
  Q_OBJECT
  LawSubjects subjects_;

 private slots:
  void initTestCase() {
    QByteArray failed;
    QVERIFY2(subjects_.calibrateAll(&failed), failed.constData());
  }

  void shoulderReachesTargetsTwentyDegreesAway_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("toDeg");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s up 20->40", s) << QByteArray(s) << 20.0 << 40.0;
      QTest::addRow("%s down 45->25", s) << QByteArray(s) << 45.0 << 25.0;
      QTest::addRow("%s up 50->65", s) << QByteArray(s) << 50.0 << 65.0;
    }
  }
  void shoulderReachesTargetsTwentyDegreesAway() {
    QFETCH(QByteArray, name);
    QFETCH(double, fromDeg);
    QFETCH(double, toDeg);
    auto& s = subjects_[name];
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ShoulderLaw law;
    configureShoulder(law, s, config);
    JointActivation activation(law, config);
    placeAt(p, {fromDeg * kDeg, 0.2, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderElevation, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(std::abs(deg(run.measuredAtEnd) - toDeg) < 1.0,
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    // The reference reaches the target after N1 + N = 100 samples (4 s); the error rule cannot fire before.
    // (the rule may fire on the very sample the reference arrives: S3 tracks it to within 1 deg)
    QVERIFY2(run.activeTicks >= config.reference_hold_samples + config.reference_transition_samples,
             qPrintable(QString("ended after %1 active ticks").arg(run.activeTicks)));
    QVERIFY(run.activeTicks < 200);
    // Locked with the holding charge: the arm stays where it was placed.
    QVERIFY2(std::abs(deg(run.trueAfterHold) - toDeg) < 1.5,
             qPrintable(QString::number(deg(run.trueAfterHold))));
    // Smooth reference, no overshoot worth the name.
    const double overshoot = toDeg > fromDeg
                                 ? deg(maxFrom(run.truth, 0)) - toDeg
                                 : toDeg - deg(*std::min_element(run.truth.begin(), run.truth.end()));
    QVERIFY2(overshoot < 2.0, qPrintable(QString::number(overshoot)));
    // Charges only within the calibrated bounds, on the medial deltoid only.
    for (const JointTick& t : run.ticks) {
      if (t.phase == JointPhase::Active) {
        QVERIFY(t.signal >= stim(s, Muscle::DeltoidMedial).threshold_uC - 1e-9);
        QVERIFY(t.signal <= stim(s, Muscle::DeltoidMedial).max_uC + 1e-9);
      }
    }
  }

  void shoulderStoresItsFinalIntensityForTheNextActivation_data() { LawSubjects::addRows(); }
  void shoulderStoresItsFinalIntensityForTheNextActivation() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ShoulderLaw law;
    configureShoulder(law, s, config);
    const double first = law.storedIntensity();
    JointActivation activation(law, config);
    placeAt(p, {25 * kDeg, 0.2, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderElevation, 45 * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    // The first ramp (1.5 s = 38 samples, linear) went to the stored (threshold) intensity.
    QCOMPARE(countRamp(run), 38);
    QVERIFY(std::abs(run.ticks[0].signal * 38 - first) < 1e-9);
    QVERIFY(std::abs(run.ticks[37].signal - first) < 1e-12);
    // The final intensity is what the arm was held with while the brake engaged, and it is stored.
    const auto locking = std::find_if(run.ticks.begin(), run.ticks.end(),
                                      [](const JointTick& t) { return t.phase == JointPhase::Locking; });
    QVERIFY(locking != run.ticks.end());
    QCOMPARE(locking->signal, run.lastSignal);
    // What is stored is the mean charge of the last second of control (the last sample carries ~1 uC of
    // amplified encoder noise).
    const double stored = meanOfLastActive(run, 25);
    QVERIFY(std::abs(law.storedIntensity() - stored) < 1e-9);
    QCOMPARE(law.rampTarget(), law.storedIntensity());
    // The next activation ramps to it with the brake locked.
    const ActivationRun next = runActivation(p, activation, Joint::ShoulderElevation, 65 * kDeg);
    QCOMPARE(countRamp(next), 38);
    for (int i = 0; i < 38; ++i) {
      QVERIFY(next.ticks[i].brake_locked);
      QVERIFY(std::abs(next.ticks[i].signal - stored * (i + 1) / 38) < 1e-9);
    }
    QCOMPARE(next.ticks[38].phase, JointPhase::Active);
    QVERIFY(std::abs(law.storedIntensity() - meanOfLastActive(next, 25)) < 1e-9);
  }

  // 2.5.2: the controller is initialised to apply the stored intensity, so that the arm does not move
  // while the reference holds the activation angle (the first N1 = 25 samples).
  void shoulderNextActivationStartsBumpless_data() { LawSubjects::addRows(); }
  void shoulderNextActivationStartsBumpless() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    MotionConfig config;
    // 25 -> 45 deg, then the next activation (toward 65 deg) from where the first one locked: the worst
    // deviation from that angle during the hold phase. storeMean = the mean of the first activation's
    // last 25 samples (1 s) is stored instead of what the law stored itself.
    const auto holdDeviation = [&](bool storeMean, double& last, double& mean25) {
      const auto patient = motion_test::freshPatient(s);
      if (!patient) {
        return std::nan("");
      }
      auto& p = *patient;
      ShoulderLaw law;
      configureShoulder(law, s, config);
      JointActivation activation(law, config);
      placeAt(p, {25 * kDeg, 0.2, 1.0});
      const ActivationRun first = runActivation(p, activation, Joint::ShoulderElevation, 45 * kDeg);
      last = first.lastSignal;
      mean25 = meanOfLastActive(first, 25);
      if (first.end != JointEnd::Reached) {
        return std::nan("");
      }
      if (storeMean) {
        law.setStoredIntensity(mean25);
      }
      const double y0 = p.trueAngles()[0];
      const ActivationRun next = runActivation(p, activation, Joint::ShoulderElevation, 65 * kDeg);
      double worst = 0.0;
      for (int i = 38; i < 38 + config.reference_hold_samples; ++i) {
        worst = std::max(worst, std::abs(next.truth[static_cast<std::size_t>(i)] - y0));
      }
      return worst;
    };
    double last = 0.0, mean25 = 0.0;
    const double asStored = holdDeviation(false, last, mean25);
    double unused1 = 0.0, unused2 = 0.0;
    const double withMean = holdDeviation(true, unused1, unused2);
    // The law's bumpless start does work when it is given the charge that held the arm...
    QVERIFY2(deg(withMean) < 1.5, qPrintable(QString::number(deg(withMean))));
    // ...and what it stores itself (the mean of its last second) starts it as well.
    QVERIFY2(deg(asStored) < 1.5,
             qPrintable(QString("%1 deg; stored %2 uC, mean of the last 25 samples %3 uC")
                            .arg(deg(asStored))
                            .arg(last)
                            .arg(mean25)));
  }

  void shoulderTargetBeyondTheMaximumChargeSaturates_data() { LawSubjects::addRows(); }
  void shoulderTargetBeyondTheMaximumChargeSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ShoulderLaw law;
    const double limit = loweredLimit(s);
    configureShoulder(law, s, config, limit);
    JointActivation activation(law, config);
    // 115 deg is inside the joint range (0..120) but above what the charge limit can lift.
    placeAt(p, {90 * kDeg, 0.2, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderElevation, 115 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, limit);
    QVERIFY(deg(run.measuredAtEnd) < 110.0);
    // At least the last 2 s were at the maximum.
    int atMax = 0;
    for (auto it = run.ticks.rbegin(); it != run.ticks.rend(); ++it) {
      if (it->phase != JointPhase::Active) {
        continue;
      }
      if (it->signal < limit) {
        break;
      }
      ++atMax;
    }
    QVERIFY2(atMax >= 51, qPrintable(QString::number(atMax)));
    QVERIFY(run.activeTicks < 376);  // not the time-out
  }

  // Anti-windup (2.5.2, Astrom & Wittenmark): 5 s pushing toward a target the charge limit cannot
  // reach, then a reachable one. With the observer the controller leaves saturation at once and settles
  // near the new target; without it the wound-up integrator keeps the charge at the limit and the joint
  // stays far past the new target.
  void antiWindupOnTheIdentifiedModel_data() { LawSubjects::addRows(); }
  void antiWindupOnTheIdentifiedModel() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    const auto& fit = s.calibration.shoulder.fit;
    const double uMin = stim(s, Muscle::DeltoidMedial).threshold_uC;
    const double uMax = stim(s, Muscle::DeltoidMedial).max_uC;
    const double uOp = std::clamp(fit.input_offset_uC, uMin, uMax);
    const double gain = identification::staticGain(fit.model);
    QVERIFY(gain > 0.0 && std::isfinite(gain));
    const double ceiling = gain * (uMax - uOp);  // the highest the limit can hold, rad above rest
    const double unreachable = ceiling + 10 * kDeg;
    const double reachable = ceiling - 10 * kDeg;
    QVERIFY(reachable > 3 * kDeg);
    const auto worstMiss = [&](control::RstController::AntiWindup mode) {
      control::RstController controller;
      if (!controller.configure(s.calibration.shoulder.design, uMin, uMax, mode).ok()) {
        return std::nan("");
      }
      controller.reset(uOp, 0.0, 0.0);
      ArxPlant plant(fit.model, uOp);
      double worst = 0.0;
      for (int k = 0; k < 25 * 15; ++k) {
        const double r = k < 125 ? unreachable : reachable;
        plant.apply(controller.step(r, plant.angle()));
        if (k >= 125 + 50) {  // 2 s after the switch
          worst = std::max(worst, std::abs(plant.angle() - reachable));
        }
      }
      return worst;
    };
    const double observer = worstMiss(control::RstController::AntiWindup::Observer);
    const double none = worstMiss(control::RstController::AntiWindup::None);
    QVERIFY2(deg(observer) < 3.0, qPrintable(QString::number(deg(observer))));
    QVERIFY2(deg(none) > deg(observer) + 5.0,
             qPrintable(QString("%1 vs %2").arg(deg(none)).arg(deg(observer))));
  }

  // The same on the patient, with the controller run exactly as ShoulderLaw runs it (angles relative to
  // the activation angle, bumpless start at the stored intensity), since ShoulderLaw itself offers only
  // the observer mode.
  void antiWindupOnThePatient_data() { LawSubjects::addRows(); }
  void antiWindupOnThePatient() {
    QFETCH(QByteArray, name);
    auto& s = subjects_[name];
    const double uMin = stim(s, Muscle::DeltoidMedial).threshold_uC;
    const double uMax = loweredLimit(s);
    // Where the charge limit holds the arm, measured on the patient with a plain constant charge.
    double ceiling = 0.0;
    {
      const auto patient = motion_test::freshPatient(s);
      QVERIFY(patient);
      placeAt(*patient, {60 * kDeg, 0.2, 1.0});
      patient->setBrakes({false, true, true});
      for (int k = 0; k < 200; ++k) {
        patient->send({0, 0, 0, uMax});
        patient->advance(kSamplePeriod);
      }
      ceiling = patient->trueAngles()[0];
    }
    QVERIFY(ceiling > 70 * kDeg && ceiling < 115 * kDeg);
    const double reachable = ceiling - 15 * kDeg;
    constexpr int kWindup = 8 * 25;  // 8 s toward a target 20 deg above the ceiling
    const auto worstMiss = [&](control::RstController::AntiWindup mode) {
      control::RstController controller;
      const auto patient = motion_test::freshPatient(s);
      if (!patient || !controller.configure(s.calibration.shoulder.design, uMin, uMax, mode).ok()) {
        return std::nan("");
      }
      auto& p = *patient;
      placeAt(p, {reachable - 15 * kDeg, 0.2, 1.0});
      const double y0 = p.read().angles[0];
      controller.reset(uMin + 0.5 * (uMax - uMin), 0.0, 0.0);
      double worst = 0.0;
      for (int k = 0; k < kWindup + 25 * 10; ++k) {
        const double r = k < kWindup ? ceiling + 20 * kDeg : reachable;
        const double y = p.read().angles[0];
        const double u = controller.step(r - y0, y - y0);
        p.send({0, 0, 0, u});
        p.setBrakes({false, true, true});
        p.advance(kSamplePeriod);
        if (k >= kWindup + 75) {  // from 3 s after the switch
          worst = std::max(worst, std::abs(p.trueAngles()[0] - reachable));
        }
      }
      return worst;
    };
    const double observer = worstMiss(control::RstController::AntiWindup::Observer);
    const double none = worstMiss(control::RstController::AntiWindup::None);
    QVERIFY2(deg(observer) < 3.0, qPrintable(QString::number(deg(observer))));
    QVERIFY2(deg(none) > deg(observer) + 5.0,
             qPrintable(QString("%1 vs %2").arg(deg(none)).arg(deg(observer))));
  }
};

QTEST_GUILESS_MAIN(TstShoulderLawOnPatient)
#include "tst_shoulder_law_on_patient.moc"
