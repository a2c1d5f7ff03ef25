// reachstim-cli ik --params P.json --target X,Y,Z
// The exoskeleton angles (rad) that put the hand at a global target (m), inside the default joint limits.
#include "app/bedside/files/kinematics_json.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "engine/kinematics/inverse_kinematics.h"

#include <QCoreApplication>

namespace reachstim::cli {

int runIkCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("params", "P.json",
                 QCoreApplication::translate("Cli", "kinematic parameters (the JSON calibrate prints)"));
  args.addOption("target", "X,Y,Z",
                 QCoreApplication::translate("Cli", "hand position in the global frame (m)"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto path = args.required("params");
  if (!path) {
    return fail(command, path.error());
  }
  auto target = args.triple("target");
  if (!target) {
    return fail(command, target.error());
  }
  auto params = bedside::readKinematicsFile(*path);
  if (!params) {
    return fail(command, params.error());
  }
  auto angles = inverseKinematics(params->arm, *target);
  if (!angles) {
    return fail(command, angles.error());
  }
  return printJson({{"angles", toJson(*angles)}});
}

}  // namespace reachstim::cli
