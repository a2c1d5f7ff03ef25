#pragma once
// What `reachstim-cli soak` does (docs/SAFETY.md "Randomised soak"): N trials, each on a subject sampled
// inside the cohort ranges (`trial --subject random:SEED`) with a drill of random faults at random times
// (`trial --fault`), through the same set-up, headless trial and file writers as `reachstim-cli trial`
// (runSubject, writeTrialDirectory); each trial checked by checkSoakTrial. DIR/soak.csv gets one row per
// trial, DIR/summary.json the totals. Progress on stderr.

#include "app/cli/soak_check.h"
#include "engine/common/result.h"
#include "engine/tasks/task_definition.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <random>
#include <string>

namespace reachstim::cli {

struct SoakOptions {
  int trials = 100;
  std::uint64_t seed = 1;
  bool keep_timeseries = false;  // each trial's files in DIR/T0001 ...
  QString dir;
};

struct SoakResult {
  QJsonObject summary;  // what DIR/summary.json holds
  int violations = 0;   // trials on which the property failed
};

// Trial `trial` (1-based) of the soak drawn from `seed`: its own generator, so a trial's subject and faults
// do not depend on how many trials run. Any thread; pure.
std::mt19937_64 soakTrialRandom(std::uint64_t seed, int trial);

// One trial's drill as `trial --fault` takes it, 1 or 2 faults separated by ';' ("estop@12.34;
// brake_open:phi_u@20.10"), times uniform in [0, horizon_s) to the hundredth of a second. Allocates.
std::string sampleFaults(std::mt19937_64& random, double horizon_s);

// An error only for options or files; a trial that breaks the property is a row and a violation, a trial
// that cannot be set up a row with outcome "error" (counted in the summary's "not_run").
Result<SoakResult> runSoak(const tasks::TaskDefinition& task, const SoakOptions& options);

}  // namespace reachstim::cli
