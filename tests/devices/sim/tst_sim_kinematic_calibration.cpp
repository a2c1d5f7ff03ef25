// The paper's kinematic calibration (section 2.4.1) run on every simulated subject: the therapist's
// hands place the unlocked arm in the twelve suggested poses, encoders and tracker are averaged for a
// second per pose, and the engine's Gauss-Newton calibration estimates the nine parameters. It must
// recover the true segment lengths within 7 mm, and its residual must land in the paper's 0.4-1.8 cm
// (Table 2), which comes from the deflection the rigid model of equation (1) does not contain.
#include "engine/kinematics/calibration_poses.h"
#include "engine/kinematics/pose_calibration.h"
#include "sim_test_support.h"

#include <QtTest>

using namespace reachstim;
using namespace reachstim::sim;
using namespace reachstim::sim::test;

namespace {

struct CalibrationRun {
  std::vector<CalibrationPose> poses;
  double guide_seconds = 0.0;
  bool all_settled = true;
};

CalibrationRun collectPoses(const SubjectParams& s) {
  CalibrationRun run;
  auto vp = makePatient(s);
  if (!vp) {
    run.all_settled = false;
    return run;
  }
  vp->setBrakes({false, false, false});
  for (const Eigen::Vector3d& target : suggestedCalibrationPoses()) {
    vp->guideTo({target[0], target[1], target[2]}, 0.6);  // ~35 deg/s, a calm human pace
    const double start = vp->time();
    while (!vp->guideSettled() && vp->time() - start < 10.0) {
      vp->advance(kSamplePeriod);
    }
    run.all_settled = run.all_settled && vp->guideSettled();
    run.guide_seconds += vp->time() - start;
    // Average one second of encoder readings and of the distinct valid camera frames.
    Eigen::Vector3d angles = Eigen::Vector3d::Zero(), hand = Eigen::Vector3d::Zero();
    int frames = 0;
    double last_frame = -1.0;
    for (int k = 0; k < 25; ++k) {
      const ExoskeletonReading r = vp->read();
      angles += Eigen::Vector3d(r.angles[0], r.angles[1], r.angles[2]) / 25.0;
      const TrackerSample t = vp->latest();
      if (t.valid && t.time_s != last_frame) {
        hand += t.hand_k;
        ++frames;
        last_frame = t.time_s;
      }
      vp->advance(kSamplePeriod);
    }
    run.all_settled = run.all_settled && frames > 10;
    run.poses.push_back({angles, hand / std::max(frames, 1)});
  }
  vp->releaseGuide();
  return run;
}

}  // namespace

class TstSimKinematicCalibration : public QObject {
  Q_OBJECT
 private slots:
  void recoversLengthsWithThePapersResidual_data() {
    QTest::addColumn<QString>("subject");
    for (const char* s : {"S1", "S2", "S3", "S4", "S5"}) {
      QTest::newRow(s) << QString(s);
    }
  }
  void recoversLengthsWithThePapersResidual() {
    QFETCH(QString, subject);
    const SubjectParams s = preset(qPrintable(subject));
    const CalibrationRun run = collectPoses(s);
    QVERIFY(run.all_settled);
    QCOMPARE(run.poses.size(), std::size_t(12));
    auto result = calibrateKinematics(run.poses);
    QVERIFY2(result.ok(), result.error().c_str());
    const ArmGeometry& arm = result->params.arm;
    qInfo(
        "%s: l_u %.1f mm (true %.1f), l_f %.1f mm (true %.1f), phi_f %.1f deg (true %.1f), RMS %.2f cm, "
        "12 poses guided in %.0f s",
        qPrintable(subject), arm.l_u * 1e3, s.upper_arm_length_m * 1e3, arm.l_f * 1e3,
        s.forearm_length_m * 1e3, arm.phi_f / kDeg, s.humeral_rotation_rad / kDeg, result->rms_m * 100,
        run.guide_seconds);
    // devices/sim/README.md: lengths within 7 mm (measured: 6.3 mm at most, S5's forearm).
    QVERIFY(std::abs(arm.l_u - s.upper_arm_length_m) < 0.007);
    QVERIFY(std::abs(arm.l_f - s.forearm_length_m) < 0.007);
    QVERIFY2(result->rms_m >= 0.004 && result->rms_m <= 0.018, qPrintable(QString::number(result->rms_m)));
    // The camera pose is found too, up to what the sag shifts into it: the arm hangs lower than the rigid
    // model says in most poses, which a higher (and slightly nearer) camera explains in part. So the error
    // is upward, a little forward, and hardly sideways (measured: up 2.0-6.4 cm, x -0.6 to -2.3 cm,
    // sideways 0.3 cm at most); without the sag the camera is found within 3 mm (below).
    const Eigen::Vector3d camera_error = result->params.tracker.t_k - s.tracker_translation_m;
    qInfo("%s: camera position off by %.1f cm (x %.1f, y %.1f, z %.1f)", qPrintable(subject),
          camera_error.norm() * 100, camera_error.x() * 100, camera_error.y() * 100, camera_error.z() * 100);
    QVERIFY(std::abs(camera_error.y()) < 0.005);
    QVERIFY(std::abs(camera_error.x()) < 0.03);
    QVERIFY(camera_error.z() > 0.0 && camera_error.z() < 0.075);
  }

  void aRigidExoskeletonLeavesOnlyTrackerNoise() {
    SubjectParams s = preset("S5");
    s.deflection = {0, 0, 0, 0, 0, s.deflection.marker_from_wrist_m};
    s.sensors.tracker_depth_scale_error = 0.0;
    auto result = calibrateKinematics(collectPoses(s).poses);
    QVERIFY2(result.ok(), result.error().c_str());
    qInfo("S5 without deflection: RMS %.2f cm", result->rms_m * 100);
    // Measured: RMS 0.10 cm (devices/sim/README.md), lengths within 0.4 mm, camera within 1.1 mm.
    QVERIFY(result->rms_m < 0.0015);
    QVERIFY(std::abs(result->params.arm.l_u - s.upper_arm_length_m) < 0.002);
    QVERIFY(std::abs(result->params.arm.l_f - s.forearm_length_m) < 0.002);
    const double camera_error = (result->params.tracker.t_k - s.tracker_translation_m).norm();
    qInfo("S5 without deflection: camera position off by %.2f cm", camera_error * 100);
    QVERIFY(camera_error < 0.003);
  }

  // The camera's depth calibration error (VIRTUAL_PATIENT.md 4.2) is no rigid transform: the 12-pose fit
  // cannot take it out, so the residual and the camera's pose come out worse than with noise alone.
  void theCamerasDepthErrorIsNotFittedAway() {
    SubjectParams s = preset("S5");
    s.deflection = {0, 0, 0, 0, 0, s.deflection.marker_from_wrist_m};
    s.sensors.tracker_depth_scale_error = 0.0;
    auto exact = calibrateKinematics(collectPoses(s).poses);
    s.sensors.tracker_depth_scale_error = kDepthScaleErrorMax;
    auto scaled = calibrateKinematics(collectPoses(s).poses);
    QVERIFY(exact.ok() && scaled.ok());
    const double exactCamera = (exact->params.tracker.t_k - s.tracker_translation_m).norm();
    const double scaledCamera = (scaled->params.tracker.t_k - s.tracker_translation_m).norm();
    qInfo("S5, rigid, depth 2 %% off: RMS %.2f cm (exact depth %.2f), camera off by %.1f cm (%.1f)",
          scaled->rms_m * 100, exact->rms_m * 100, scaledCamera * 100, exactCamera * 100);
    QVERIFY(scaled->rms_m > exact->rms_m);
    QVERIFY(scaledCamera > exactCamera + 0.005);
  }
};

QTEST_GUILESS_MAIN(TstSimKinematicCalibration)
#include "tst_sim_kinematic_calibration.moc"
