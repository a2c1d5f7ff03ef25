#pragma once
// The table of reachstim-cli commands. Each command is one function in its own <name>_command.cpp,
// that declares its options on the CommandOptions main() made for it (name, usage line and the arguments
// after the command name), parses them and returns the process exit code.

#include <QString>

#include <span>

namespace reachstim::cli {

class CommandOptions;

struct Command {
  const char* name;
  const char* synopsis;  // the command and its options, as typed ("fk --params P.json ..."): never translated
  const char* summary;   // what it does, in English: usageLine() translates it (QT_TRANSLATE_NOOP "Cli")
  int (*run)(CommandOptions& options);
  // Writes PDFs: main() makes a QGuiApplication (QPdfWriter needs fonts) instead of a QCoreApplication.
  bool needs_gui = false;
};

std::span<const Command> commands();

// One line "<synopsis>   <summary>", the summary in the locale's language: its line in "reachstim-cli help"
// and the first of "<command> --help".
QString usageLine(const Command& command);

}  // namespace reachstim::cli
