// reachstim-cli study [--no-slip-correction] [--repeat 5] [--seed N] --out DIR
// The paper's validation (section 2.6) on the virtual patient: subjects S1-S5, five drinking trials each.
// Each subject's trial files go into DIR/S1 ... DIR/S5; DIR/tables.md and DIR/tables.csv hold our figures
// in the layout of Tables 2-4 beside the paper's. Progress on stderr.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/trial_runner.h"
#include "app/reports/study_tables.h"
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
  args.addOption("repeat", "N",
                 QCoreApplication::translate("Cli", "trials per subject, 1 to 100 (default 5)"));
  args.addOption("seed", "N",
                 QCoreApplication::translate(
                     "Cli", "seed of the virtual patients, a non-negative whole number (default 1)"));
  args.addOption("task", "NAME",
                 QCoreApplication::translate("Cli", "the task (resources/tasks/; default drinking)"));
  args.addOption("out", "DIR",
                 QCoreApplication::translate("Cli", "folder for S1 ... S5, tables.md and tables.csv"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto out = args.required("out");
  auto repeat = args.number("repeat", 5);
  auto seed = args.number("seed", 1);
  if (!out || !repeat || !seed) {
    return fail(command, !out ? out.error() : !repeat ? repeat.error() : seed.error());
  }
  if (*repeat < 1 || *repeat > 100 || *repeat != std::floor(*repeat) || *seed < 0 ||
      *seed != std::floor(*seed)) {
    return fail(command, "--repeat must be 1..100 and --seed a non-negative whole number");
  }
  auto task = task_files::loadTaskResource(args.value("task", "drinking"));
  if (!task) {
    return fail(command, task.error());
  }
  TrialRunOptions options;
  options.repeat = static_cast<int>(*repeat);
  options.seed = static_cast<std::uint64_t>(*seed);
  options.slip_correction = !args.has("no-slip-correction");

  std::vector<reports::SubjectStudy> study;
  QJsonArray subjects;
  for (const auto& subject : sim::cohortS1toS5()) {
    auto run = runSubject(subject, *task, options);
    if (!run) {
      std::fprintf(stderr, "reachstim-cli study: %s\n", run.error().c_str());
      return 1;
    }
    const QString name = QString::fromStdString(subject.name);
    auto summary = writeTrialDirectory(QDir(*out).filePath(name), *run);
    if (!summary) {
      return fail(command, summary.error());
    }
    subjects.append(*summary);
    study.push_back(reports::SubjectStudy{name, run->setup.kinematics.rms_m, std::move(run->trials)});
  }
  QString error;
  if (!reports::writeStudyTables(*out, study, options.slip_correction, &error)) {
    return fail(command, error.toStdString());
  }
  return printJson(QJsonObject{{"subjects", subjects},
                               {"tables_md", QDir(*out).filePath("tables.md")},
                               {"tables_csv", QDir(*out).filePath("tables.csv")}});
}

}  // namespace reachstim::cli
