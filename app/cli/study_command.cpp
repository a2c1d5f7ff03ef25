// reachstim-cli study [--cohort random [--count N]] [--controller paper|reachstim] [--no-slip-correction]
// [--no-tracker-correction] [--no-learning] [--repeat 5] [--seed N] --out DIR
// The paper's validation (section 2.6) on the virtual patient: subjects S1-S5, or with --cohort random N
// subjects sampled inside the cohort ranges (docs/VIRTUAL_PATIENT.md section 4) from --seed, five drinking
// trials each. Each subject's trial files go into DIR/S1 ... DIR/S5 (DIR/R01 ... for a random cohort);
// DIR/tables.md and DIR/tables.csv hold our figures in the layout of Tables 2-4 beside the paper's. A
// subject that cannot be set up is reported there and the others go on (study_runner.h); exit code 0 when
// at least one subject ran, 1 when none did. Progress on stderr.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/study_runner.h"
#include "app/task_files/task_library.h"
#include "devices/sim/subject.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>

#include <cmath>
#include <cstdio>

namespace reachstim::cli {

int runStudyCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addFlag("no-slip-correction", QCoreApplication::translate(
                                         "Cli", "the paper's controller, without the brake-slip correction"));
  addControllerOption(args);
  addTrackerCorrectionFlag(args);
  addCalibrationPosesOption(args);
  args.addFlag("no-learning", QCoreApplication::translate(
                                  "Cli", "no trial-to-trial learning of the start charges (as trial)"));
  args.addOption("repeat", "N",
                 QCoreApplication::translate("Cli", "trials per subject, 1 to 100 (default 5)"));
  args.addOption("seed", "N",
                 QCoreApplication::translate(
                     "Cli", "seed of the virtual patients, a non-negative whole number (default 1)"));
  args.addOption("task", "NAME",
                 QCoreApplication::translate("Cli", "the task (resources/tasks/; default drinking)"));
  args.addOption("cohort", "random",
                 QCoreApplication::translate(
                     "Cli", "instead of S1-S5, subjects sampled inside the cohort ranges from --seed"));
  args.addOption("count", "N",
                 QCoreApplication::translate("Cli", "with --cohort: subjects, 1 to 999 (default 20)"));
  args.addOption("out", "DIR",
                 QCoreApplication::translate(
                     "Cli", "folder for S1 ... S5 (R01 ... with --cohort), tables.md and tables.csv"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto out = args.required("out");
  auto repeat = args.number("repeat", 5);
  auto seed = args.number("seed", 1);
  auto count = args.number("count", 20);
  if (!out || !repeat || !seed || !count) {
    return fail(command, !out      ? out.error()
                         : !repeat ? repeat.error()
                         : !seed   ? seed.error()
                                   : count.error());
  }
  if (args.has("cohort") && args.value("cohort") != "random") {
    return fail(command, "--cohort must be 'random', not '" + args.value("cohort").toStdString() + "'");
  }
  if (args.has("count") && !args.has("cohort")) {
    return fail(command, "--count needs --cohort random (S1-S5 are five)");
  }
  if (*count < 1 || *count > 999 || *count != std::floor(*count)) {
    return fail(command, "--count must be a whole number from 1 to 999");
  }
  if (*repeat < 1 || *repeat > 100 || *repeat != std::floor(*repeat) || *seed < 0 ||
      *seed != std::floor(*seed)) {
    return fail(command, "--repeat must be 1..100 and --seed a non-negative whole number");
  }
  if (*seed > 9007199254740992.0) {  // 2^53: every whole number up to it is exact in the parsed double
    return fail(command, "--seed must be at most 9007199254740992");
  }
  auto task = task_files::loadTaskResource(args.value("task", "drinking"));
  if (!task) {
    return fail(command, task.error());
  }
  TrialRunOptions options;
  options.repeat = static_cast<int>(*repeat);
  options.seed = static_cast<std::uint64_t>(*seed);
  if (const auto read = readControllerChoices(args, options); !read) {
    return fail(command, read.error());
  }

  const auto cohort =
      args.has("cohort") ? sim::randomCohort(options.seed, static_cast<int>(*count)) : sim::cohortS1toS5();
  auto study = runStudy(cohort, *task, options, *out);
  if (!study) {
    return fail(command, study.error());
  }
  printJson(QJsonObject{{"subjects", study->subjects},
                        {"task_success_fraction", study->task_success_fraction},
                        {"tables_md", QDir(*out).filePath("tables.md")},
                        {"tables_csv", QDir(*out).filePath("tables.csv")}});
  return study->failed < static_cast<int>(cohort.size()) ? kExitOk : 1;  // 1: nobody could be measured
}

}  // namespace reachstim::cli
