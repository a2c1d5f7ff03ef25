// reachstim-cli soak --trials N --seed S [--keep-timeseries] --out DIR
// The randomised soak (docs/SAFETY.md "Randomised soak"): N drinking trials on subjects sampled inside the
// cohort ranges, each with faults and emergency stops at random times, each checked for the property (no
// charge above its calibrated maximum, every endangering fault safe within one tick, no locked joint
// drifting past the slip threshold without a reported slip). DIR/soak.csv one row per trial,
// DIR/summary.json the totals (also on stdout). Exit 0 when the property holds on every trial, 1 when it
// fails on any or a trial could not be run, 2 for bad options.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/soak_runner.h"
#include "app/task_files/task_library.h"

#include <QCoreApplication>

#include <cmath>

namespace reachstim::cli {

int runSoakCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("trials", "N", QCoreApplication::translate("Cli", "trials, 1 to 100000"));
  args.addOption(
      "seed", "S",
      QCoreApplication::translate("Cli", "seed of the subjects and faults, a non-negative whole number"));
  args.addFlag("keep-timeseries",
               QCoreApplication::translate("Cli", "also write each trial's files into DIR/T0001 ..."));
  args.addOption("out", "DIR", QCoreApplication::translate("Cli", "folder for soak.csv and summary.json"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto out = args.required("out");
  auto count = args.requiredNumber("trials");
  auto seed = args.requiredNumber("seed");
  if (!out || !count || !seed) {
    return fail(command, !out ? out.error() : !count ? count.error() : seed.error());
  }
  if (*count < 1 || *count > 100000 || *count != std::floor(*count)) {
    return fail(command, "--trials must be a whole number from 1 to 100000");
  }
  // 2^53: every whole number up to it is exact in the parsed double.
  if (*seed < 0 || *seed != std::floor(*seed) || *seed > 9007199254740992.0) {
    return fail(command, "--seed must be a whole number from 0 to 9007199254740992");
  }
  auto task = task_files::loadTaskResource("drinking");
  if (!task) {
    return fail(command, task.error());
  }
  SoakOptions options;
  options.trials = static_cast<int>(*count);
  options.seed = static_cast<std::uint64_t>(*seed);
  options.keep_timeseries = args.has("keep-timeseries");
  options.dir = *out;
  auto soak = runSoak(*task, options);
  if (!soak) {
    return fail(command, soak.error());
  }
  printJson(soak->summary);
  return soak->summary["property_holds"].toBool() ? kExitOk : 1;
}

}  // namespace reachstim::cli
