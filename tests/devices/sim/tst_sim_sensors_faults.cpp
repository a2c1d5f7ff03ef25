// Sensors (encoder noise and quantisation; the 30 Hz tracker's frame, latency, noise and dropouts),
// the therapist's hands, determinism, and every injected fault.
#include "devices/sim/tracker_model.h"
#include "sim_test_support.h"

#include <QtTest>

#include <thread>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

class TstSimSensorsFaults : public QObject {
  Q_OBJECT
 private slots:
  void encodersAreNoisyAndQuantised() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    const double step = vp->subject().sensors.encoder_step_rad;
    double sum_sq = 0.0;
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      const ExoskeletonReading r = vp->read();
      QVERIFY(r.valid);
      const double e = r.angles[0] - vp->trueAngles()[0];
      sum_sq += e * e;
      QVERIFY(std::abs(r.angles[0] / step - std::round(r.angles[0] / step)) < 1e-6);
      vp->advance(0.001);
    }
    const double rms = std::sqrt(sum_sq / n);
    QVERIFY2(rms > 0.18 * kDeg && rms < 0.24 * kDeg, qPrintable(QString::number(rms / kDeg)));
  }

  void trackerDeliversNoisyDelayedFramesAt30Hz() {
    const SubjectParams s = preset("S2");
    auto vp = makePatient(s);
    QVERIFY(vp);
    const Eigen::Matrix3d rk = trackerRotation(s.tracker_euler_rad);
    Eigen::Vector3d expected_k = rk.transpose() * (vp->trueHandGlobal() - s.tracker_translation_m);
    expected_k.z() *= 1.0 + s.sensors.tracker_depth_scale_error;  // the camera's own depth error (4.2)
    int frames = 0, invalid = 0;
    double last = -1.0;
    Eigen::Vector3d sq = Eigen::Vector3d::Zero();
    for (int k = 0; k < 60 * 250; ++k) {  // 60 s, looked at every 4 ms
      vp->advance(0.004);
      const TrackerSample t = vp->latest();
      if (t.time_s == last || t.time_s == 0.0) {
        continue;
      }
      last = t.time_s;
      ++frames;
      const double age = vp->time() - t.time_s;
      QVERIFY(age >= s.sensors.tracker_latency_s - 1e-9 && age < s.sensors.tracker_latency_s + 0.005);
      if (!t.valid) {
        ++invalid;
        continue;
      }
      sq += (t.hand_k - expected_k).cwiseAbs2();
    }
    QVERIFY2(std::abs(frames - 1800) <= 2, qPrintable(QString::number(frames)));
    QVERIFY2(invalid > 5 && invalid < 200, qPrintable(QString::number(invalid)));  // occasional dropouts
    const Eigen::Vector3d rms = (sq / (frames - invalid)).cwiseSqrt();
    QVERIFY(rms.x() > 0.001 && rms.x() < 0.004);  // lateral ~2.5 mm
    QVERIFY(rms.z() > 0.003 && rms.z() < 0.006);  // depth ~4 mm
  }

  void guidedArmSettlesAndHolds() {
    auto vp = makePatient(preset("S4"));
    QVERIFY(vp);
    vp->setBrakes({false, false, false});
    const JointArray target{70 * kDeg, 30 * kDeg, 100 * kDeg};
    vp->guideTo(target, 0.6);
    QVERIFY(!vp->guideSettled());
    double t = 0.0;
    while (!vp->guideSettled() && t < 10.0) {
      vp->advance(kSamplePeriod);
      t += kSamplePeriod;
    }
    QVERIFY2(vp->guideSettled(), qPrintable(QString::number(t)));
    QVERIFY(t > 1.5);  // at a human pace, not a jump (the longest way is 60 deg at ~34 deg/s)
    vp->advance(3.0);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      QVERIFY(std::abs(vp->trueAngles()[j] - target[j]) < 0.3 * kDeg);
    }
    vp->releaseGuide();
    QVERIFY(!vp->guideSettled());
    vp->advance(2.0);
    QVERIFY(vp->trueAngles()[0] < target[0] - 5 * kDeg);  // unsupported, the arm sinks again
  }

  void sameSubjectAndInputsGiveTheSameRun() {
    const auto run = [] {
      auto vp = makePatient(preset("S3"));
      vp->setBrakes({false, true, true});
      runTicks(*vp, only(Muscle::DeltoidMedial, 6.0), 3.0);
      const ExoskeletonReading r = vp->read();
      return std::pair{r.angles, vp->latest().hand_k};
    };
    QVERIFY(run() == run());
  }

  void nanAngleAndInvalidEncoders() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    FaultInjection f;
    f.nan_angle[index(Joint::Elbow)] = true;
    vp->setFaults(f);
    ExoskeletonReading r = vp->read();
    QVERIFY(std::isnan(r.angles[index(Joint::Elbow)]));
    QVERIFY(std::isfinite(r.angles[index(Joint::ShoulderElevation)]));
    f = {};
    f.encoders_invalid = true;
    vp->setFaults(f);
    QVERIFY(!vp->read().valid);
    vp->setFaults({});
    QVERIFY(vp->read().valid);
  }

  void frozenEncodersRepeatTheLastReading() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    vp->setPose({60 * kDeg, 0.0, 20 * kDeg});
    const ExoskeletonReading before = vp->read();
    FaultInjection f;
    f.freeze_encoders = true;
    vp->setFaults(f);
    vp->setBrakes({false, false, false});
    vp->advance(2.0);  // the arm sinks
    QVERIFY(vp->trueAngles()[0] < 40 * kDeg);
    QVERIFY(vp->read().angles == before.angles);
    vp->setFaults({});
    QVERIFY(vp->read().angles[0] < 40 * kDeg);
  }

  void stimulatorThatDoesNotAcknowledge() {
    auto vp = makePatient(preset("S2"));
    QVERIFY(vp);
    QVERIFY(vp->send(only(Muscle::Biceps, 3.0)));
    FaultInjection f;
    f.stimulator_no_ack = true;
    vp->setFaults(f);
    QVERIFY(!vp->send(only(Muscle::Biceps, 6.0)));
    QCOMPARE(vp->appliedCharge()[index(Muscle::Biceps)], 3.0);  // the device kept its last output
    vp->stopAll();                                              // the emergency path still works
    vp->advance(0.004);                                         // applied before the next physics step
    QCOMPARE(vp->appliedCharge()[index(Muscle::Biceps)], 0.0);
    vp->advance(1.0);
    QCOMPARE(vp->muscleTorque(Muscle::Biceps), 0.0);
    QVERIFY(vp->description().find("S2") != std::string::npos);
  }

  // The emergency stop's immediate path: another thread stops the output and locks the brakes while
  // a tick is under way; what that tick still sends cannot undo it.
  void emergencyPathsFromAnotherThread() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    vp->setBrakes({false, false, false});
    QVERIFY(vp->send(only(Muscle::Biceps, 8.0)));
    vp->advance(0.2);
    QVERIFY(vp->brakeHoldingFraction(Joint::Elbow) == 0.0);
    std::thread other([&] {
      vp->stopAll();
      vp->lockAllBrakes();
    });
    other.join();
    QVERIFY(vp->send(only(Muscle::Biceps, 8.0)));  // the tick that was already deciding
    vp->setBrakes({false, false, false});
    vp->advance(0.004);
    QCOMPARE(vp->appliedCharge()[index(Muscle::Biceps)], 0.0);
    vp->advance(0.1);  // the coils engage within 30 ms
    for (Joint j : kAllJoints) {
      QCOMPARE(vp->brakeHoldingFraction(j), 1.0);
    }
    QVERIFY(vp->read().brakes_locked == (BrakeArray{true, true, true}));
    vp->setBrakes({false, true, true});  // a later command overrides it again
    vp->advance(0.2);
    QVERIFY(vp->brakeHoldingFraction(Joint::ShoulderElevation) < 1.0);
  }

  void brakeFailingOpenLetsTheArmFall() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    vp->setPose({60 * kDeg, 0.0, 20 * kDeg});
    FaultInjection f;
    f.brake_fails_open[index(Joint::ShoulderElevation)] = true;
    vp->setFaults(f);
    vp->advance(2.0);
    QVERIFY(!vp->read().brakes_locked[index(Joint::ShoulderElevation)]);  // the board senses the open coil
    QVERIFY(vp->read().brakes_locked[index(Joint::Elbow)]);
    QCOMPARE(vp->brakeHoldingFraction(Joint::ShoulderElevation), 0.0);
    QVERIFY(vp->trueAngles()[0] < 45 * kDeg);
    QVERIFY(std::abs(vp->trueAngles()[2] - 20 * kDeg) < 0.01 * kDeg);  // the elbow brake still holds
  }

  void trackerLossAndExtraLoad() {
    auto vp = makePatient(preset("S1"));
    QVERIFY(vp);
    vp->advance(0.5);
    QVERIFY(vp->latest().valid || vp->latest().time_s > 0);  // frames arrive
    FaultInjection f;
    f.tracker_lost = true;
    f.extra_load_Nm[index(Joint::ShoulderRotation)] = 2.0;  // below the 2.5 Nm brake
    vp->setFaults(f);
    const double phi = vp->trueAngles()[1];
    vp->advance(1.0);
    QVERIFY(!vp->latest().valid);
    QVERIFY(std::abs(vp->trueAngles()[1] - phi) < 0.01 * kDeg);
    vp->setBrakes({true, false, true});  // released: the load turns the arm
    vp->advance(1.0);
    QVERIFY(vp->trueAngles()[1] > phi + 5 * kDeg);
    vp->setFaults({});
    vp->advance(0.2);
    QVERIFY(vp->latest().valid);
  }
};

QTEST_GUILESS_MAIN(TstSimSensorsFaults)
#include "tst_sim_sensors_faults.moc"
