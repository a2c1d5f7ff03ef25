#pragma once
// The table of reachstim-cli commands. Each command is one function in its own <name>_command.cpp,
// that declares its options on the CommandOptions main() made for it (name, usage line and the arguments
// after the command name), parses them and returns the process exit code.

#include <span>

namespace reachstim::cli {

class CommandOptions;

struct Command {
  const char* name;
  const char* usage;  // one line, shown by "reachstim-cli help" and first by "<command> --help"
  int (*run)(CommandOptions& options);
  // Writes PDFs: main() makes a QGuiApplication (QPdfWriter needs fonts) instead of a QCoreApplication.
  bool needs_gui = false;
};

std::span<const Command> commands();

}  // namespace reachstim::cli
