// The three joint controllers of paper 2.5.2-2.5.5 on the virtual patient, one activation at a time with
// the two other brakes locked: the shoulder's pole-placement RST (designed from the step response
// identified on the patient, patient_bench.h) tracking the cosine reference, and the sign-integral laws of
// the horizontal rotation and the elbow. Each must end by the right deactivation rule: |error| < 1 deg for a
// reachable target, saturation for one the muscle cannot hold or a joint limit blocks, the 15 s time-out
// when the law is too slow; and it must leave the intensity for the next activation behind. The
// sign-integral joints run with the velocity lead of MotionConfig, as SequentialMover::configure sets it.
// The anti-windup check compares the RST's observer with its no-anti-windup mode, on an ARX plant with
// the subject's identified parameters and on the patient itself.
#include "engine/control/rst_controller.h"
#include "engine/motion/elbow_law.h"
#include "engine/motion/rotation_law.h"
#include "engine/motion/shoulder_law.h"
#include "tests/engine/motion/patient_bench.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace reachstim;
using namespace reachstim::motion;
using reachstim::motion_test::ActivationRun;
using reachstim::motion_test::calibrate;
using reachstim::motion_test::CalibratedSubject;
using reachstim::motion_test::holdLocked;
using reachstim::motion_test::placeAt;
using reachstim::motion_test::runActivation;

namespace {

double deg(double rad) {
  return rad / kDeg;
}

// Peak and trough of a series from index `from` on.
double maxFrom(const std::vector<double>& v, std::size_t from) {
  return *std::max_element(v.begin() + static_cast<std::ptrdiff_t>(from), v.end());
}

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

// The |error| < 1 deg rule as MotionConfig configures it for the sign-integral joints: the last Active
// sample was inside the band, or -- with the velocity lead -- the angle extrapolated `lead` seconds
// ahead from the last three samples was inside it or past the target.
bool metTheErrorRule(const ActivationRun& run, double target, double lead, double tolerance) {
  std::size_t last = 0;
  for (std::size_t i = 0; i < run.ticks.size(); ++i) {
    if (run.ticks[i].phase == JointPhase::Active) {
      last = i;
    }
  }
  const double y = run.measured[last];
  if (std::abs(target - y) < tolerance) {
    return true;
  }
  if (lead <= 0.0 || last < 3) {
    return false;
  }
  const double predicted = y + (y - run.measured[last - 3]) / (3 * kSamplePeriod) * lead;
  return std::abs(target - predicted) < tolerance || (target - y > 0) != (target - predicted > 0);
}

}  // namespace

class TstJointLawsOnPatient : public QObject {
  Q_OBJECT
  std::map<std::string, CalibratedSubject> subjects_;

  CalibratedSubject& subject(const QByteArray& name) { return subjects_.at(name.toStdString()); }
  static const MuscleCalibration& stim(const CalibratedSubject& s, Muscle m) {
    return muscle(s.calibration.stimulation, m);
  }
  static void configureShoulder(ShoulderLaw& law, const CalibratedSubject& s, const MotionConfig& config) {
    law.configure(s.calibration.shoulder.design, stim(s, Muscle::DeltoidMedial).threshold_uC,
                  stim(s, Muscle::DeltoidMedial).max_uC, config);
    law.setStoredIntensity(stim(s, Muscle::DeltoidMedial).threshold_uC);  // as the first trial starts
  }
  static void configureRotation(RotationLaw& law, const CalibratedSubject& s, const MotionConfig& config) {
    law.configure(config.rotation_slope_uC, stim(s, Muscle::DeltoidAnterior).max_uC,
                  stim(s, Muscle::DeltoidPosterior).max_uC);
  }

  static void subjects() {
    QTest::addColumn<QByteArray>("name");
    QTest::newRow("S1") << QByteArray("S1");
    QTest::newRow("S3") << QByteArray("S3");
  }

 private slots:
  void initTestCase() {
    for (const char* name : {"S1", "S3"}) {
      subjects_[name] = calibrate(name);
      QVERIFY2(subjects_[name].patient, name);
      QVERIFY(subjects_[name].calibration.shoulder.design.R.size() >= 2);
    }
  }

  // --- shoulder flexion/extension (2.5.2, 2.5.3) ---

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
    auto& s = subject(name);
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
    QVERIFY(run.activeTicks > config.reference_hold_samples + config.reference_transition_samples);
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

  void shoulderStoresItsFinalIntensityForTheNextActivation_data() { subjects(); }
  void shoulderStoresItsFinalIntensityForTheNextActivation() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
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
  void shoulderNextActivationStartsBumpless_data() { subjects(); }
  void shoulderNextActivationStartsBumpless() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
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

  void shoulderTargetBeyondTheMaximumChargeSaturates_data() { subjects(); }
  void shoulderTargetBeyondTheMaximumChargeSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ShoulderLaw law;
    configureShoulder(law, s, config);
    JointActivation activation(law, config);
    // 115 deg is inside the joint range (0..120) but above what the calibrated maximum can lift.
    placeAt(p, {90 * kDeg, 0.2, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderElevation, 115 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, stim(s, Muscle::DeltoidMedial).max_uC);
    QVERIFY(deg(run.measuredAtEnd) < 110.0);
    // At least the last 2 s were at the maximum.
    int atMax = 0;
    for (auto it = run.ticks.rbegin(); it != run.ticks.rend(); ++it) {
      if (it->phase != JointPhase::Active) {
        continue;
      }
      if (it->signal < stim(s, Muscle::DeltoidMedial).max_uC) {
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
  void antiWindupOnTheIdentifiedModel_data() { subjects(); }
  void antiWindupOnTheIdentifiedModel() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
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
  void antiWindupOnThePatient_data() { subjects(); }
  void antiWindupOnThePatient() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const double uMin = stim(s, Muscle::DeltoidMedial).threshold_uC;
    const double uMax = stim(s, Muscle::DeltoidMedial).max_uC;
    // Where the maximum charge holds the arm, measured on the patient with a plain constant charge.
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

  // --- shoulder horizontal rotation (2.5.4) ---

  void rotationReachesTargetsTwentyDegreesAway_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("toDeg");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s inward 10->30", s) << QByteArray(s) << 10.0 << 30.0;
      QTest::addRow("%s outward 20->0", s) << QByteArray(s) << 20.0 << 0.0;
    }
  }
  void rotationReachesTargetsTwentyDegreesAway() {
    QFETCH(QByteArray, name);
    QFETCH(double, fromDeg);
    QFETCH(double, toDeg);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    RotationLaw law;
    configureRotation(law, s, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets it
    placeAt(p, {45 * kDeg, fromDeg * kDeg, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderRotation, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(metTheErrorRule(run, toDeg * kDeg, config.rotation_lead_s, config.tolerance_rad),
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    // u_r(0) = 0 and no ramp: the brake is released on the first tick, the charge moves 0.3 uC per sample.
    QCOMPARE(run.ticks[0].phase, JointPhase::Active);
    QVERIFY(std::abs(std::abs(run.ticks[0].signal) - config.rotation_slope_uC) < 1e-12);
    for (std::size_t i = 1; i < run.ticks.size(); ++i) {
      if (run.ticks[i].phase == JointPhase::Active) {
        QVERIFY(std::abs(run.ticks[i].signal - run.ticks[i - 1].signal) <= config.rotation_slope_uC + 1e-12);
      }
    }
    QEXPECT_FAIL(
        "",
        "BUG motion_config.h rotation_slope_uC = 0.3: the law crosses the 1 deg band at 40-60 deg/s "
        "with the deltoid near its maximum, the Locking tick holds that charge, and the joint slides "
        "10-20 deg past the target through the locked brake (the 40 ms lead of bbdca08 does not help)",
        Continue);
    QVERIFY2(std::abs(deg(run.trueAfterHold) - toDeg) < 1.5,
             qPrintable(QString("%1 deg 1 s after locking").arg(deg(run.trueAfterHold))));
  }

  void rotationAgainstItsRangeSaturates_data() { subjects(); }
  void rotationAgainstItsRangeSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    RotationLaw law;
    configureRotation(law, s, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.rotation_lead_s);  // as SequentialMover::configure sets it
    // 100 deg inward is beyond the exoskeleton's 95 deg stop and what the anterior deltoid can hold.
    placeAt(p, {45 * kDeg, 80 * kDeg, 1.0});
    const ActivationRun run = runActivation(p, activation, Joint::ShoulderRotation, 100 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, stim(s, Muscle::DeltoidAnterior).max_uC);
    QVERIFY(deg(run.measuredAtEnd) < 96.0);
  }

  // --- elbow (2.5.5) ---

  void elbowReachesTargetsTwentyDegreesAway_data() {
    QTest::addColumn<QByteArray>("name");
    QTest::addColumn<double>("fromDeg");
    QTest::addColumn<double>("toDeg");
    for (const char* s : {"S1", "S3"}) {
      QTest::addRow("%s flex 60->80", s) << QByteArray(s) << 60.0 << 80.0;
      QTest::addRow("%s flex 90->110", s) << QByteArray(s) << 90.0 << 110.0;
    }
  }
  void elbowReachesTargetsTwentyDegreesAway() {
    QFETCH(QByteArray, name);
    QFETCH(double, fromDeg);
    QFETCH(double, toDeg);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ElbowLaw law;
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.elbow_lead_s);  // as SequentialMover::configure sets it
    placeAt(p, {30 * kDeg, 0.2, fromDeg * kDeg});
    const ActivationRun run = runActivation(p, activation, Joint::Elbow, toDeg * kDeg);
    QCOMPARE(run.end, JointEnd::Reached);
    QVERIFY2(metTheErrorRule(run, toDeg * kDeg, config.elbow_lead_s, config.tolerance_rad),
             qPrintable(QString::number(deg(run.measuredAtEnd))));
    for (const JointTick& t : run.ticks) {
      QVERIFY(t.signal >= 0.0 && t.signal <= stim(s, Muscle::Biceps).max_uC + 1e-9);
    }
    QEXPECT_FAIL(
        "",
        "BUG elbow law: with c_e = 0.067 uC/sample the forearm passes the 1 deg band at 50-100 deg/s "
        "(after dropping when the brake opens), and slides 10-20 deg through the 1.5 Nm brake (the 40 ms "
        "lead of bbdca08 does not help)",
        Continue);
    QVERIFY2(std::abs(deg(run.trueAfterHold) - toDeg) < 1.5,
             qPrintable(QString("%1 deg 1 s after locking").arg(deg(run.trueAfterHold))));
  }

  // The first elbow activation of a session has no previous intensity; the middle of the calibrated
  // biceps range stands in for it (as the trial set-up passes it on), so the law ramps to half of that.
  // The forearm must not fall while the biceps charge builds up.
  void elbowFirstActivationHoldsTheForearm_data() { subjects(); }
  void elbowFirstActivationHoldsTheForearm() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ElbowLaw law;
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    law.setLastIntensity(0.5 * (stim(s, Muscle::Biceps).threshold_uC + stim(s, Muscle::Biceps).max_uC));
    JointActivation activation(law, config);
    activation.setLeadTime(config.elbow_lead_s);
    placeAt(p, {30 * kDeg, 0.2, 60 * kDeg});
    const ActivationRun run = runActivation(p, activation, Joint::Elbow, 80 * kDeg);
    QVERIFY(run.end != JointEnd::None);
    const double lowest = deg(*std::min_element(run.truth.begin(), run.truth.end()));
    QEXPECT_FAIL(
        "",
        "BUG first elbow activation: the ramp goes to half of the stand-in intensity, about the biceps "
        "onset (2.2-2.7 uC), so when the brake opens the forearm falls from 60 to 45-47 deg before "
        "0.067 uC/sample can hold it",
        Continue);
    QVERIFY2(lowest > 55.0, qPrintable(QString("the forearm fell to %1 deg").arg(lowest)));
  }

  void elbowStoresItsFinalIntensityAndRampsToHalfOfIt_data() { subjects(); }
  void elbowStoresItsFinalIntensityAndRampsToHalfOfIt() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ElbowLaw law;
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    law.setLastIntensity(4.0);
    JointActivation activation(law, config);
    activation.setLeadTime(config.elbow_lead_s);  // as SequentialMover::configure sets it
    placeAt(p, {30 * kDeg, 0.2, 100 * kDeg});
    const ActivationRun run = runActivation(p, activation, Joint::Elbow, 120 * kDeg);
    QVERIFY(run.end != JointEnd::None && run.end != JointEnd::Aborted);
    // 1 s ramp to 50 % of the previous final intensity (2 uC), brake locked; the integrator starts there.
    int ramp = 0;
    for (const JointTick& t : run.ticks) {
      if (t.phase == JointPhase::RampUp) {
        ++ramp;
        QVERIFY(t.brake_locked);
        QVERIFY(std::abs(t.signal - 2.0 * ramp / 25) < 1e-12);
      }
    }
    QCOMPARE(ramp, 25);
    QVERIFY(std::abs(run.ticks[25].signal - 2.0) <= config.elbow_slope_uC + 1e-12);
    // The final intensity is stored, and the next ramp goes to half of it.
    QCOMPARE(law.lastIntensity(), run.lastSignal);
    QVERIFY(std::abs(law.rampTarget() - 0.5 * run.lastSignal) < 1e-12);
    QCOMPARE(law.rampDuration(), run.lastSignal > 0.0 ? 1.0 : 0.0);
  }

  void elbowAgainstTheJointStopSaturates_data() { subjects(); }
  void elbowAgainstTheJointStopSaturates() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    ElbowLaw law;
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    law.setLastIntensity(stim(s, Muscle::Biceps).max_uC);
    JointActivation activation(law, config);
    activation.setLeadTime(config.elbow_lead_s);  // as SequentialMover::configure sets it
    // The exoskeleton's elbow stops at 152 deg; 160 deg cannot be reached however hard the biceps pulls.
    placeAt(p, {30 * kDeg, 0.2, 140 * kDeg});
    const ActivationRun run = runActivation(p, activation, Joint::Elbow, 160 * kDeg);
    QCOMPARE(run.end, JointEnd::Saturated);
    QCOMPARE(run.lastSignal, stim(s, Muscle::Biceps).max_uC);
    QVERIFY(deg(maxFrom(run.truth, 0)) < 153.0);
    QCOMPARE(law.lastIntensity(), stim(s, Muscle::Biceps).max_uC);
  }

  void elbowTooSlowTimesOut_data() { subjects(); }
  void elbowTooSlowTimesOut() {
    QFETCH(QByteArray, name);
    auto& s = subject(name);
    const auto patient = motion_test::freshPatient(s);
    QVERIFY(patient);
    auto& p = *patient;
    MotionConfig config;
    config.elbow_slope_uC = 0.0067;  // the paper's printed 6.7 nAs per sample, read literally
    ElbowLaw law;
    law.configure(stim(s, Muscle::Biceps).max_uC, config);
    JointActivation activation(law, config);
    activation.setLeadTime(config.elbow_lead_s);  // as SequentialMover::configure sets it
    placeAt(p, {30 * kDeg, 0.2, 60 * kDeg});
    const ActivationRun run = runActivation(p, activation, Joint::Elbow, 80 * kDeg);
    QCOMPARE(run.end, JointEnd::TimedOut);
    QCOMPARE(run.activeTicks, 376);  // > 15 s
    // It was still climbing: neither bound held the signal for 2 s.
    QVERIFY(run.lastSignal > 0.0 && run.lastSignal < stim(s, Muscle::Biceps).max_uC);
    QVERIFY(std::abs(run.lastSignal - 375 * 0.0067) < 0.05);
  }
};

QTEST_GUILESS_MAIN(TstJointLawsOnPatient)
#include "tst_joint_laws_on_patient.moc"
