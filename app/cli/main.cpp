// reachstim-cli: headless entry point. JSON on stdout; one-line errors on stderr with exit code 2.
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"

#include <QCoreApplication>

#include <cstdio>

namespace {

int printHelp() {
  std::printf("usage: reachstim-cli <command> [options]\n\ncommands:\n");
  for (const auto& command : reachstim::cli::commands()) {
    std::printf("  %s\n", command.usage);
  }
  return reachstim::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("reachstim-cli");
  QStringList args = QCoreApplication::arguments();
  args.removeFirst();
  if (args.isEmpty()) {
    printHelp();
    return reachstim::cli::kExitBadInput;
  }
  const QString name = args.takeFirst();
  if (name == "help" || name == "--help" || name == "-h") {
    return printHelp();
  }
  for (const auto& command : reachstim::cli::commands()) {
    if (name == command.name && command.run) {
      return command.run(args);
    }
  }
  return reachstim::cli::fail(name, "unknown command (try 'reachstim-cli help')");
}
