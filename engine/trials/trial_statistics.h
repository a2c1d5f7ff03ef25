#pragma once
// The paper's result figures computed from recorded trials (Klauer et al. 2014, section 3):
// Table 2: mean (SD) of the positioning error vector (reached - target) per subject, via exoskeleton
//          (encoder angles through the calibrated kinematics) and via tracker, over the five trials and
//          over all positions / the mouth / the object position;
// Table 3: the Euclidean norm of that mean error vector, and beside it the mean of the per-movement
//          distances, which errors of opposite sign cannot hide;
// Table 4: the mean duration of each movement and of the whole task (active controller time only).
// Any thread; allocates.

#include "engine/trials/trial_record.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace reachstim::trials {

enum class ErrorSource { Exoskeleton, Tracker };

struct ErrorSummary {
  int count = 0;                                   // movements that entered
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d sd = Eigen::Vector3d::Zero();    // sample SD per axis, m
  double mean_norm_m = 0.0;                        // Table 3: |mean error vector|
  double mean_distance_m = 0.0;                    // mean of |error| per movement
};

// Errors of the movements whose name is in `names` (all movements when `names` is empty).
ErrorSummary summarizeErrors(const std::vector<TrialRecord>& trials, ErrorSource source,
                             const std::vector<std::string>& names = {});

struct DurationSummary {
  std::vector<std::string> movements;  // in task order
  std::vector<double> mean_s;          // per movement, over trials
  std::vector<double> sd_s;
  double total_mean_s = 0.0;  // per trial: sum of the movements' active times; mean over trials
  double total_sd_s = 0.0;
};

DurationSummary summarizeDurations(const std::vector<TrialRecord>& trials);

}  // namespace reachstim::trials
