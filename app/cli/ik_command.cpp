// reachstim-cli ik --params P.json --target X,Y,Z
// The exoskeleton angles (rad) that put the hand at a global target (m), inside the default joint limits.
#include "app/bedside/files/kinematics_json.h"
#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "engine/kinematics/inverse_kinematics.h"

namespace reachstim::cli {

int runIkCommand(const QStringList& arguments) {
  const QString command = "ik";
  auto args = CliArgs::parse(arguments);
  if (!args) {
    return fail(command, args.error());
  }
  if (const QStringList unknown = args->unknown({"params", "target"}); !unknown.isEmpty()) {
    return fail(command, "unknown option " + unknown.join(", ").toStdString());
  }
  auto path = args->required("params");
  if (!path) {
    return fail(command, path.error());
  }
  auto target = args->triple("target");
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
