#include "app/cli/commands.h"

namespace reachstim::cli {

// Declarations of the command entry points (one file each).
int runFkCommand(const QStringList& args);
int runIkCommand(const QStringList& args);
int runCalibrateCommand(const QStringList& args);

namespace {
// Register new commands here, in the order "help" lists them.
constexpr Command kCommands[] = {
    {"help", "help                      list the commands", nullptr},
    {"fk", "fk --params P.json --angles TU,PU,TF   hand position (m) for angles (rad)", runFkCommand},
    {"ik", "ik --params P.json --target X,Y,Z      angles (rad) for a hand position (m)", runIkCommand},
    {"calibrate", "calibrate --poses POSES.csv            9-parameter kinematic calibration",
     runCalibrateCommand},
};
}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

}  // namespace reachstim::cli
