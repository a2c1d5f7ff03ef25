#pragma once
// The 9-parameter kinematic calibration of Klauer et al. 2014, section 2.4.1: N >= 9 poses (12 in the
// paper's clinic), each with measured exoskeleton angles and the tracker's hand position, give
// Theta = [l_u l_f phi_f phi theta psi t_k] by minimising equation (5) with Gauss-Newton.

#include "engine/common/result.h"
#include "engine/kinematics/calibration_model.h"
#include "engine/kinematics/kinematic_params.h"

#include <Eigen/Core>

#include <vector>

namespace reachstim {

// The paper's "N >= 9 positions must be visited" (section 2.4.1).
inline constexpr int kMinCalibrationPoses = 9;

struct PoseCalibrationOptions {
  ArmGeometry nominal;       // initial guess for l_u, l_f, phi_f
  int max_iterations = 100;  // Gauss-Newton iterations per start
  // Converged when the step is this small relative to |Theta| (m and rad mixed: both are O(1)).
  double step_tolerance = 1e-10;
  // Refused as degenerate when, after scaling each Jacobian column to unit length, the smallest
  // singular value is below this fraction of the largest.
  double rank_tolerance = 1e-7;
};

struct PoseCalibrationResult {
  KinematicParams params;
  double rms_m = 0.0;  // RMS over the poses of |p_FK - p_tracker,global| (the paper's Table 2 figure)
  Eigen::Matrix<double, 9, 1> std_error = Eigen::Matrix<double, 9, 1>::Zero();  // Theta order, m and rad
  int iterations = 0;  // Gauss-Newton iterations of the winning start
};

// Gauss-Newton with the analytic Jacobian and a backtracking line search, started from the nominal
// geometry with the tracker transform from Eigen::umeyama (Kabsch) between tracker and FK points, and
// from a few other starts; the best converged one wins. std_error = sqrt(diag(sigma^2 (J^T J)^-1)) with
// sigma^2 = SSR / (3N - 9). Errors: fewer than 9 poses, non-finite input, poses that do not determine all
// nine parameters (e.g. all equal, or all with a straight elbow), non-convergence, non-physical lengths.
// Any non-real-time thread (allocates); not real-time safe.
Result<PoseCalibrationResult> calibrateKinematics(const std::vector<CalibrationPose>& poses,
                                                  const PoseCalibrationOptions& options = {});

// RMS of the 3D distance between the FK and the transformed tracker points, m.
// Any non-real-time thread (allocates).
double rmsResidual(const KinematicParams& params, const std::vector<CalibrationPose>& poses);

}  // namespace reachstim
