// reachstim-cli fk --params P.json --angles TU,PU,TF
// The hand position (global frame, m) of equation (1) for exoskeleton angles in rad.
#include "app/bedside/files/kinematics_json.h"
#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "engine/kinematics/arm_geometry.h"

namespace reachstim::cli {

int runFkCommand(const QStringList& arguments) {
  const QString command = "fk";
  auto args = CliArgs::parse(arguments);
  if (!args) {
    return fail(command, args.error());
  }
  if (const QStringList unknown = args->unknown({"params", "angles"}); !unknown.isEmpty()) {
    return fail(command, "unknown option " + unknown.join(", ").toStdString());
  }
  auto path = args->required("params");
  if (!path) {
    return fail(command, path.error());
  }
  auto angles = args->triple("angles");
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
