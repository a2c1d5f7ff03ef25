#pragma once
// The table of reachstim-cli commands. Each command is one function in its own <name>_command.cpp,
// taking the arguments after the command name and returning the process exit code.

#include <QStringList>

#include <span>

namespace reachstim::cli {

struct Command {
  const char* name;
  const char* usage;  // one line, shown by "reachstim-cli help"
  int (*run)(const QStringList& args);
  // Writes PDFs: main() makes a QGuiApplication (QPdfWriter needs fonts) instead of a QCoreApplication.
  bool needs_gui = false;
};

std::span<const Command> commands();

}  // namespace reachstim::cli
