#pragma once
// What `reachstim-cli study` does with its cohort (S1-S5 or a random one): each subject set up and its
// trials run (runSubject), its files written into DIR/<name> (writeTrialDirectory), then DIR/tables.md and
// DIR/tables.csv over all of them. A subject that cannot be set up or run is reported, never dropped: its
// folder holds only summary.json {"subject", "error"}, its rows in the tables say why, and the others go on.

#include "app/cli/trial_runner.h"

#include <QJsonArray>

namespace reachstim::cli {

struct StudyResult {
  QJsonArray subjects;                 // per subject in cohort order: its summary.json
  int failed = 0;                      // subjects that could not be set up or run
  double task_success_fraction = 0.0;  // over every trial of the subjects that ran (trial_success.h)
};

// An error only when a file cannot be written; a failed subject is a result. Progress on stderr.
Result<StudyResult> runStudy(const std::vector<sim::SubjectParams>& cohort, const tasks::TaskDefinition& task,
                             const TrialRunOptions& options, const QString& dir);

}  // namespace reachstim::cli
