// reachstim-cli fk --params P.json --angles TU,PU,TF
// The hand position (global frame, m) of equation (1) for exoskeleton angles in rad.
#include "app/bedside/files/kinematics_json.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "engine/kinematics/arm_geometry.h"

#include <QCoreApplication>

namespace reachstim::cli {

int runFkCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption("params", "P.json",
                 QCoreApplication::translate("Cli", "kinematic parameters (the JSON calibrate prints)"));
  args.addOption("angles", "TU,PU,TF",
                 QCoreApplication::translate("Cli", "exoskeleton angles theta_u, phi_u, theta_f (rad)"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto path = args.required("params");
  if (!path) {
    return fail(command, path.error());
  }
  auto angles = args.triple("angles");
  if (!angles) {
    return fail(command, angles.error());
  }
  auto params = bedside::readKinematicsFile(*path);
  if (!params) {
    return fail(command, params.error());
  }
  return printJson({{"position", toJson(forwardKinematics(params->arm, *angles))}});
}

}  // namespace reachstim::cli
