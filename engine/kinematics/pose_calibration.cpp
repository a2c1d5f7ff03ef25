#include "engine/kinematics/pose_calibration.h"

#include "engine/common/c_format.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace reachstim {
namespace {

constexpr double kPi = std::numbers::pi;
const char* const kThetaNames[kKinematicParamCount] = {"l_u", "l_f", "phi_f", "phi", "theta",
                                                       "psi", "t_x", "t_y",   "t_z"};

std::string format(const char* pattern, double value) {
  char text[64];
  formatC(text, sizeof text, pattern, value);
  return text;
}

// The tracker transform that best maps the tracker points onto the FK points of `arm` (Kabsch, via
// Eigen::umeyama without scaling; REALTIME_GAZE_TRACKING.md section 4.1).
TrackerTransform fitTracker(const ArmGeometry& arm, const std::vector<CalibrationPose>& poses) {
  Eigen::Matrix3Xd tracker(3, poses.size()), global(3, poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    tracker.col(static_cast<Eigen::Index>(i)) = poses[i].hand_k;
    global.col(static_cast<Eigen::Index>(i)) = forwardKinematics(arm, poses[i].angles);
  }
  const Eigen::Matrix4d t = Eigen::umeyama(tracker, global, false);
  return fromRotation(t.topLeftCorner<3, 3>(), t.topRightCorner<3, 1>());
}

// Equation (1) is linear in (l_u, l_f cos phi_f, l_f sin phi_f, l_f) once the tracker points are fixed:
// p = s a R e_x + s b R e_y - (l_u + c l_f) R e_z with R = R(tu, pu), s, c = sin, cos(theta_f).
// Alternating this linear fit with the Kabsch fit gives a start that does not rely on the nominal lengths.
KinematicParams alternatingStart(const ArmGeometry& nominal, const std::vector<CalibrationPose>& poses) {
  KinematicParams p{nominal, fitTracker(nominal, poses)};
  const Eigen::Index n = static_cast<Eigen::Index>(poses.size());
  for (int round = 0; round < 5; ++round) {
    Eigen::MatrixXd a(3 * n, 4);
    Eigen::VectorXd y(3 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d& q = poses[static_cast<size_t>(i)].angles;
      const Eigen::Matrix3d r = rotationR(q[0], q[1]);
      const double s = std::sin(q[2]), c = std::cos(q[2]);
      a.block<3, 1>(3 * i, 0) = -r.col(2);
      a.block<3, 1>(3 * i, 1) = s * r.col(0);
      a.block<3, 1>(3 * i, 2) = s * r.col(1);
      a.block<3, 1>(3 * i, 3) = -c * r.col(2);
      y.segment<3>(3 * i) = p.tracker.toGlobal(poses[static_cast<size_t>(i)].hand_k);
    }
    const auto qr = a.colPivHouseholderQr();
    if (qr.rank() < 4) {
      break;  // the poses do not excite the elbow; Gauss-Newton's rank check will say so
    }
    const Eigen::Vector4d x = qr.solve(y);
    const ArmGeometry arm{x[0], 0.5 * (x[3] + std::hypot(x[1], x[2])), std::atan2(x[2], x[1])};
    if (!(arm.l_u > 0.05 && arm.l_u < 2.0 && arm.l_f > 0.05 && arm.l_f < 2.0)) {
      break;
    }
    p = {arm, fitTracker(arm, poses)};
  }
  return p;
}

struct ScaledSvd {
  Eigen::VectorXd scale;  // column norms of J
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  double ratio = 0.0;  // smallest / largest singular value of J with unit columns
};

ScaledSvd decompose(const Eigen::MatrixXd& j) {
  ScaledSvd d;
  d.scale = j.colwise().norm().transpose().cwiseMax(1e-300);
  d.svd.compute(j * d.scale.cwiseInverse().asDiagonal(), Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = d.svd.singularValues();
  d.ratio = s[0] > 0.0 ? s[s.size() - 1] / s[0] : 0.0;
  return d;
}

constexpr const char* kDegeneratePrefix = "the poses do not determine all 9 parameters";

std::string degenerateMessage(const ScaledSvd& d, const KinematicParams& p, double tolerance) {
  // The parameters with a large share in the (near) null space are the ones the poses cannot fix.
  const Eigen::VectorXd& s = d.svd.singularValues();
  Eigen::Index nullity = 1;
  while (nullity < s.size() && s[s.size() - 1 - nullity] < tolerance * s[0]) {
    ++nullity;
  }
  const Eigen::VectorXd share = d.svd.matrixV().rightCols(nullity).rowwise().norm();
  std::string names;
  for (int i = 0; i < kKinematicParamCount; ++i) {
    if (share[i] > 0.5) {
      names += (names.empty() ? "" : ", ") + std::string(kThetaNames[i]);
    }
  }
  std::string message = std::string(kDegeneratePrefix) + " (" + names +
                        " undetermined; singular value ratio " + format("%.1e", d.ratio) + ")";
  if (std::abs(std::cos(p.tracker.euler[1])) < 1e-3) {
    message += "; the tracker's x axis is vertical, where the Z-Y-X Euler angles are singular";
  } else {
    message += "; spread the poses over different elbow and shoulder angles";
  }
  return message;
}

struct Fit {
  KinematicParams params;
  double ssr = 0.0;
  int iterations = 0;
};

// Gauss-Newton on equation (5); the backtracking line search only shortens the Gauss-Newton step.
Result<Fit> gaussNewton(const std::vector<CalibrationPose>& poses, const KinematicParams& start,
                        const PoseCalibrationOptions& options) {
  KinematicTheta theta = toTheta(start);
  Eigen::VectorXd r = calibrationResiduals(start, poses);
  double ssr = r.squaredNorm();
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    const KinematicParams current = fromTheta(theta);
    const ScaledSvd d = decompose(calibrationJacobian(current, poses));
    if (d.ratio < options.rank_tolerance) {
      return Error{degenerateMessage(d, current, options.rank_tolerance)};
    }
    const KinematicTheta step = d.scale.cwiseInverse().cwiseProduct(d.svd.solve(-r));
    if (step.norm() <= options.step_tolerance * (1.0 + theta.norm())) {
      return Fit{current, ssr, iteration};
    }
    // For the Gauss-Newton step, the linear model predicts the decrease |J step|^2 = |P r|^2.
    const double predicted = (d.svd.matrixU().transpose() * r).squaredNorm();
    if (predicted <= 1e-24 + 1e-14 * ssr) {
      return Fit{current, ssr, iteration};  // at the minimum to round-off; the step is noise
    }
    if (iteration == options.max_iterations) {
      break;
    }
    bool accepted = false;
    for (double alpha = 1.0; alpha > 1e-6 && !accepted; alpha *= 0.5) {
      const KinematicTheta trial = theta + alpha * step;
      const Eigen::VectorXd trialResiduals = calibrationResiduals(fromTheta(trial), poses);
      const double trialSsr = trialResiduals.squaredNorm();
      if (std::isfinite(trialSsr) && trialSsr <= ssr - 1e-4 * alpha * predicted) {  // Armijo condition
        theta = trial;
        r = trialResiduals;
        ssr = trialSsr;
        accepted = true;
      }
    }
    if (!accepted) {
      return Error{
          "calibration did not converge: no step along the Gauss-Newton direction reduces the error "
          "(rms " +
          format("%.2f", 100.0 * std::sqrt(ssr / static_cast<double>(poses.size()))) + " cm)"};
    }
  }
  return Error{"calibration did not converge in " + std::to_string(options.max_iterations) +
               " Gauss-Newton iterations (rms " +
               format("%.2f", 100.0 * std::sqrt(ssr / static_cast<double>(poses.size()))) + " cm)"};
}

// One representative of the angles: phi_f and the Euler angles wrapped, theta in [-90, 90] deg.
KinematicParams canonical(const KinematicParams& p) {
  KinematicParams c = p;
  c.arm.phi_f = std::remainder(p.arm.phi_f, 2.0 * kPi);
  c.tracker = fromRotation(p.tracker.rotation(), p.tracker.t_k);
  return c;
}

}  // namespace

double rmsResidual(const KinematicParams& params, const std::vector<CalibrationPose>& poses) {
  if (poses.empty()) {
    return 0.0;
  }
  return std::sqrt(calibrationResiduals(params, poses).squaredNorm() / static_cast<double>(poses.size()));
}

Result<PoseCalibrationResult> calibrateKinematics(const std::vector<CalibrationPose>& poses,
                                                  const PoseCalibrationOptions& options) {
  if (poses.size() < static_cast<size_t>(kMinCalibrationPoses)) {
    return Error{"kinematic calibration needs at least " + std::to_string(kMinCalibrationPoses) +
                 " poses for its 9 parameters, got " + std::to_string(poses.size())};
  }
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].angles.allFinite() || !poses[i].hand_k.allFinite()) {
      return Error{"calibration pose " + std::to_string(i + 1) +
                   " has a non-finite angle or tracker coordinate"};
    }
  }
  const ArmGeometry& nominal = options.nominal;
  if (!(nominal.l_u > 0.0 && nominal.l_f > 0.0 && std::isfinite(nominal.l_u) && std::isfinite(nominal.l_f) &&
        std::isfinite(nominal.phi_f))) {
    return Error{"the nominal arm lengths must be positive and finite"};
  }

  // Starts: the alternating linear/Kabsch fit, then the nominal geometry with three humeral rotations.
  std::vector<KinematicParams> starts{alternatingStart(nominal, poses)};
  for (double phi_f : {nominal.phi_f, nominal.phi_f + 0.5, nominal.phi_f - 0.5}) {
    const ArmGeometry arm{nominal.l_u, nominal.l_f, phi_f};
    starts.push_back({arm, fitTracker(arm, poses)});
  }
  Result<Fit> best = Error{"no calibration start"};
  std::string firstError;
  for (const KinematicParams& start : starts) {
    Result<Fit> fit = gaussNewton(poses, start, options);
    if (!fit) {
      if (fit.error().rfind(kDegeneratePrefix, 0) == 0) {
        return Error{fit.error()};  // a property of the pose set, not of the start
      }
      firstError = firstError.empty() ? fit.error() : firstError;
      continue;
    }
    if (!(fit->params.arm.l_u > 0.0 && fit->params.arm.l_f > 0.0)) {
      firstError = firstError.empty() ? "calibration converged to a non-physical arm (l_u " +
                                            format("%.3f", fit->params.arm.l_u) + " m, l_f " +
                                            format("%.3f", fit->params.arm.l_f) + " m)"
                                      : firstError;
      continue;
    }
    if (!best || fit->ssr < best->ssr) {
      best = fit;
    }
  }
  if (!best) {
    return Error{firstError};
  }

  PoseCalibrationResult result;
  result.params = canonical(best->params);
  result.iterations = best->iterations;
  const Eigen::VectorXd r = calibrationResiduals(result.params, poses);
  const double n = static_cast<double>(poses.size());
  result.rms_m = std::sqrt(r.squaredNorm() / n);
  const ScaledSvd d = decompose(calibrationJacobian(result.params, poses));
  if (d.ratio < options.rank_tolerance) {
    return Error{degenerateMessage(d, result.params, options.rank_tolerance)};
  }
  // cov = sigma^2 (J^T J)^-1 with J = Js D: (J^T J)^-1 = D^-1 V S^-2 V^T D^-1.
  const double sigma2 = r.squaredNorm() / (3.0 * n - kKinematicParamCount);
  const Eigen::MatrixXd vs = d.scale.cwiseInverse().asDiagonal() * d.svd.matrixV() *
                             d.svd.singularValues().cwiseInverse().asDiagonal();
  result.std_error = (sigma2 * vs.rowwise().squaredNorm()).cwiseSqrt();
  return result;
}

}  // namespace reachstim
