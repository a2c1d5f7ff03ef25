// reachstim-cli identify --step STEP.csv [--delay 6]
// The ARX model of paper eq. (7) identified by instrumental variables from a recorded step response
// (CSV header charge_uC,theta_u_rad; one row per 40 ms sample).
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/csv_table.h"
#include "engine/identification/arx_identification.h"

#include <QCoreApplication>

#include <cmath>

namespace reachstim::cli {

int runIdentifyCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("step", "STEP.csv",
                 QCoreApplication::translate(
                     "Cli", "step response, header charge_uC,theta_u_rad, one row per 40 ms sample"));
  args.addOption("delay", "N",
                 QCoreApplication::translate("Cli", "dead time in samples, 1 to %1 (default %2)")
                     .arg(identification::kMaxDelay)
                     .arg(identification::kPaperDelay));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto path = args.required("step");
  if (!path) {
    return fail(command, path.error());
  }
  auto delay = args.number("delay", identification::kPaperDelay);
  if (!delay) {
    return fail(command, delay.error());
  }
  if (*delay != std::round(*delay) || *delay < 1 || *delay > identification::kMaxDelay) {
    return fail(command, "option --delay needs a whole number of samples between 1 and " +
                             std::to_string(identification::kMaxDelay));
  }
  auto table = readNumericCsv(*path, {"charge_uC", "theta_u_rad"});
  if (!table) {
    return fail(command, table.error());
  }
  const auto charges = table->columnValues(0);
  const auto angles = table->columnValues(1);
  auto fit = identification::identifyArxIv(charges, angles, static_cast<int>(*delay));
  if (!fit) {
    return fail(command, "'" + path->toStdString() + "': " + fit.error());
  }
  return printJson({
      {"b0", fit->model.b0},
      {"a1", fit->model.a1},
      {"a2", fit->model.a2},
      {"delay", fit->model.delay},
      {"fit_percent", fit->fit_percent},
      {"samples", static_cast<int>(charges.size())},
      {"input_offset_uC", fit->input_offset_uC},
      {"output_offset_rad", fit->output_offset_rad},
  });
}

}  // namespace reachstim::cli
