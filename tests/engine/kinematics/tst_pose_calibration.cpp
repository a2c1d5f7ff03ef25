// The 9-parameter kinematic calibration (equations (5)-(6)) on synthetic poses with known parameters.
#include "engine/kinematics/calibration_poses.h"
#include "engine/kinematics/joint_limits.h"
#include "engine/kinematics/pose_calibration.h"

#include <QtTest>

#include <random>

using namespace reachstim;

namespace {

// A plausible set-up: a camera 1.3 m in front of the shoulder looking back at the user (its z axis along
// global -x, its y axis down), slightly turned, tilted and rolled.
KinematicParams truth() {
  KinematicParams p;
  p.arm = {0.31, 0.36, 0.2};
  p.tracker.euler = {90 * kDegree + 0.1, 0.15, -90 * kDegree - 0.1};
  p.tracker.t_k = {1.3, 0.1, 0.2};
  return p;
}

// The tracker sees the FK hand through the inverse of equation (3), plus Gaussian noise per coordinate.
std::vector<CalibrationPose> synthesise(const KinematicParams& p, const std::vector<Eigen::Vector3d>& angles,
                                        double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<CalibrationPose> poses;
  for (const Eigen::Vector3d& a : angles) {
    const Eigen::Vector3d hand_k = p.tracker.toTracker(forwardKinematics(p.arm, a));
    poses.push_back({a, hand_k + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))});
  }
  return poses;
}

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class TstPoseCalibration : public QObject {
  Q_OBJECT

 private slots:
  void analyticJacobianMatchesFiniteDifferences() {
    const KinematicParams p = truth();
    const auto poses = synthesise(p, suggestedCalibrationPoses(), 0.01, 7);
    const Eigen::MatrixXd j = calibrationJacobian(p, poses);
    QCOMPARE(j.rows(), Eigen::Index(36));
    QCOMPARE(j.cols(), Eigen::Index(9));
    const KinematicTheta theta = toTheta(p);
    const double h = 1e-6;
    for (int c = 0; c < 9; ++c) {
      const KinematicTheta dt = h * KinematicTheta::Unit(c);
      const Eigen::VectorXd fd = (calibrationResiduals(fromTheta(theta + dt), poses) -
                                  calibrationResiduals(fromTheta(theta - dt), poses)) /
                                 (2 * h);
      QVERIFY2((j.col(c) - fd).norm() < 1e-7 * (1.0 + fd.norm()), qPrintable(QString("column %1").arg(c)));
    }
  }

  void thetaOrderIsThePapers() {
    const KinematicTheta t = toTheta(truth());
    QCOMPARE(t[0], 0.31);
    QCOMPARE(t[1], 0.36);
    QCOMPARE(t[2], 0.2);
    QCOMPARE(t[4], 0.15);
    QCOMPARE(t[6], 1.3);
    QCOMPARE(t[8], 0.2);
  }

  void noiseFreePosesGiveTheTruth() {
    const auto poses = synthesise(truth(), suggestedCalibrationPoses(), 0.0, 1);
    const auto r = calibrateKinematics(poses);
    QVERIFY2(r.ok(), r.error().c_str());
    QVERIFY(r->rms_m < 1e-10);
    QVERIFY((toTheta(r->params) - toTheta(truth())).norm() < 1e-8);
    QVERIFY(r->iterations >= 1 && r->iterations < 20);
    QVERIFY(r->std_error.norm() < 1e-9);
  }

  void findsParametersFarFromTheNominalGuess() {
    KinematicParams p = truth();
    p.arm = {0.25, 0.44, -0.5};
    p.tracker.euler = {2.5, -0.3, -2.0};
    p.tracker.t_k = {0.8, -0.9, 0.6};
    const auto r = calibrateKinematics(synthesise(p, suggestedCalibrationPoses(), 0.0, 1));
    QVERIFY2(r.ok(), r.error().c_str());
    QVERIFY((toTheta(r->params) - toTheta(p)).norm() < 1e-8);
  }

  void noisyPosesAgreeWithTheReportedStandardErrors() {
    // 12 poses, 5 mm noise per coordinate, as in the clinic (paper Table 2: RMS 0.4-1.8 cm).
    const double sigma = 0.005;
    const int n = 12;
    const auto r = calibrateKinematics(synthesise(truth(), suggestedCalibrationPoses(), sigma, 42));
    QVERIFY2(r.ok(), r.error().c_str());
    const KinematicTheta error = toTheta(r->params) - toTheta(truth());
    for (int i = 0; i < 9; ++i) {
      QVERIFY2(
          std::abs(error[i]) < 4 * r->std_error[i],
          qPrintable(
              QString("parameter %1: error %2, std error %3").arg(i).arg(error[i]).arg(r->std_error[i])));
    }
    // Arm lengths to a few millimetres, as a clinician would need.
    QVERIFY(r->std_error[0] < 0.005 && r->std_error[1] < 0.005);
    // E[SSR] = sigma^2 (3N - 9), so rms = sqrt(SSR / N) is about sqrt(3) sigma sqrt((3N - 9) / (3N)).
    const double expectedRms = std::sqrt(3.0) * sigma * std::sqrt((3.0 * n - 9) / (3.0 * n));
    QVERIFY2(r->rms_m > 0.6 * expectedRms && r->rms_m < 1.4 * expectedRms,
             qPrintable(QString("rms %1, expected about %2").arg(r->rms_m).arg(expectedRms)));
    QVERIFY(std::abs(rmsResidual(r->params, synthesise(truth(), suggestedCalibrationPoses(), sigma, 42)) -
                     r->rms_m) < 1e-12);
  }

  void standardErrorsAreCalibratedOverManyTrials() {
    // Over 40 seeded trials about 95 % of the estimates lie within 2 reported standard errors, and
    // the mean SSR is sigma^2 (3N - 9).
    const double sigma = 0.005;
    const int trials = 40, n = 12;
    int within = 0;
    double meanSsr = 0.0;
    for (int t = 0; t < trials; ++t) {
      const auto r = calibrateKinematics(synthesise(truth(), suggestedCalibrationPoses(), sigma, 100 + t));
      QVERIFY2(r.ok(), r.error().c_str());
      const KinematicTheta z = (toTheta(r->params) - toTheta(truth())).cwiseQuotient(r->std_error);
      within += static_cast<int>((z.array().abs() <= 2.0).count());
      meanSsr += r->rms_m * r->rms_m * n / trials;
    }
    const double fraction = within / (9.0 * trials);
    QVERIFY2(fraction > 0.88 && fraction < 0.995,
             qPrintable(QString("fraction within 2 se: %1").arg(fraction)));
    const double expectedSsr = sigma * sigma * (3 * n - 9);
    QVERIFY2(std::abs(meanSsr / expectedSsr - 1.0) < 0.15,
             qPrintable(QString("mean SSR %1, expected %2").arg(meanSsr).arg(expectedSsr)));
  }

  void refusesTooFewPoses() {
    auto angles = suggestedCalibrationPoses();
    angles.resize(8);
    const auto r = calibrateKinematics(synthesise(truth(), angles, 0.0, 1));
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error(), "at least 9") && contains(r.error(), "got 8"), r.error().c_str());
  }

  void refusesNonFiniteInput() {
    auto poses = synthesise(truth(), suggestedCalibrationPoses(), 0.0, 1);
    poses[4].hand_k.y() = std::nan("");
    const auto r = calibrateKinematics(poses);
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error(), "pose 5"), r.error().c_str());
  }

  void refusesIdenticalPoses() {
    const std::vector<Eigen::Vector3d> angles(12, Eigen::Vector3d(0.8, 0.1, 1.0));
    const auto r = calibrateKinematics(synthesise(truth(), angles, 0.0, 1));
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error(), "do not determine"), r.error().c_str());
  }

  void refusesAStraightElbowEverywhere() {
    // With theta_f = 0 in every pose only l_u + l_f is seen, and phi_f not at all.
    auto angles = suggestedCalibrationPoses();
    for (auto& a : angles) {
      a[2] = 0.0;
    }
    const auto r = calibrateKinematics(synthesise(truth(), angles, 0.002, 1));
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error(), "do not determine") && contains(r.error(), "l_u") &&
                 contains(r.error(), "l_f") && contains(r.error(), "phi_f"),
             r.error().c_str());
  }

  void aConstantBentElbowStillDeterminesTheArm() {
    // A fixed theta_f != 0 makes l_u e_z + l_f R(theta_f, phi_f) e_z a constant vector whose three
    // components still fix l_u, l_f and phi_f; only theta_f = 0 (above) is degenerate.
    auto angles = suggestedCalibrationPoses();
    for (auto& a : angles) {
      a[2] = 70 * kDegree;
    }
    const auto r = calibrateKinematics(synthesise(truth(), angles, 0.0, 1));
    QVERIFY2(r.ok(), r.error().c_str());
    QVERIFY((toTheta(r->params) - toTheta(truth())).norm() < 1e-7);
  }

  void reportsNonConvergence() {
    PoseCalibrationOptions options;
    options.max_iterations = 1;
    KinematicParams p = truth();
    p.arm = {0.25, 0.44, -0.5};
    const auto r = calibrateKinematics(synthesise(p, suggestedCalibrationPoses(), 0.005, 3), options);
    QVERIFY(!r.ok());
    QVERIFY2(contains(r.error(), "did not converge"), r.error().c_str());
  }

  void suggestedPosesAreSpreadInsideTheLimits() {
    const auto poses = suggestedCalibrationPoses();
    QCOMPARE(poses.size(), size_t(12));
    const JointLimits limits;
    const ArmGeometry nominal;
    double closest = 1e9;
    Eigen::Vector3d low = poses[0], high = poses[0];
    for (size_t i = 0; i < poses.size(); ++i) {
      QVERIFY(limits.contains(poses[i], 0.0));
      QVERIFY(poses[i][0] <= kCalibrationMaxElevation_deg * kDegree + 1e-12);
      low = low.cwiseMin(poses[i]);
      high = high.cwiseMax(poses[i]);
      for (size_t j = 0; j < i; ++j) {
        closest = std::min(
            closest, (forwardKinematics(nominal, poses[i]) - forwardKinematics(nominal, poses[j])).norm());
      }
    }
    QVERIFY2(closest > 0.14, qPrintable(QString("closest hands %1 m").arg(closest)));
    // Each joint sweeps most of a useful range (the elevation 15 deg up to the holding limit).
    QVERIFY((high - low)[0] >= 75 * kDegree);
    QVERIFY((high - low)[1] >= 60 * kDegree);
    QVERIFY((high - low)[2] >= 100 * kDegree);
  }
};

QTEST_GUILESS_MAIN(TstPoseCalibration)
#include "tst_pose_calibration.moc"
