#include "app/cli/commands.h"

namespace reachstim::cli {

// Declarations of the command entry points (one file each).

namespace {
// Register new commands here, in the order "help" lists them.
constexpr Command kCommands[] = {
    {"help", "help                      list the commands", nullptr},
};
}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

}  // namespace reachstim::cli
