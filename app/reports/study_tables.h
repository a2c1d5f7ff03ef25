#pragma once
// tables.md and tables.csv of `reachstim-cli study`: our per-subject figures in the layout of the
// paper's Tables 2, 3 and 4 (Klauer et al. 2014), with the paper's values beside them. Our S1-S5 are
// simulated subjects, not the paper's A-E; the rows stand side by side for comparison only.

#include "engine/motion/motion_config.h"
#include "engine/trials/trial_record.h"

#include <QString>

#include <vector>

namespace reachstim::reports {

struct SubjectStudy {
  QString subject;
  double calibration_rms_m = 0.0;
  std::vector<trials::TrialRecord> trials;
  QString
      failure;  // non-empty: why the subject could not be set up or run (no trials; left out of the means)
};

// Both files into `dir`; false and *error on failure. A failed subject keeps its row in every table, saying
// why; the means are over the others. `trackerCorrection`: the run allowed it (--no-tracker-correction);
// `restingPoses`: the 12 calibration poses were recorded resting in the shells, not held
// (--calibration-poses).
bool writeStudyTables(const QString& dir, const std::vector<SubjectStudy>& subjects, bool slipCorrection,
                      motion::Controller controller, bool trackerCorrection, bool restingPoses,
                      QString* error);

}  // namespace reachstim::reports
