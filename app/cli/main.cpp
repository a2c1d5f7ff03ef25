// reachstim-cli: headless entry point. JSON on stdout; one-line errors on stderr with exit code 2.
// "help" and "<command> --help" speak the locale's language (LANGUAGE, LC_ALL, LC_MESSAGES, LANG; see
// app/i18n/language.h); everything another program reads (JSON, CSV, error lines) stays English.
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/commands.h"
#include "app/i18n/language.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QLocale>

#include <cstdio>
#include <memory>

namespace {

int printHelp() {
  std::printf("%s\n\n%s\n",
              qPrintable(QCoreApplication::translate("Cli", "usage: reachstim-cli <command> [options]")),
              qPrintable(QCoreApplication::translate("Cli", "commands:")));
  for (const auto& command : reachstim::cli::commands()) {
    std::printf("  %s\n", qPrintable(reachstim::cli::usageLine(command)));
  }
  return reachstim::cli::kExitOk;
}

// The PDF commands (report, progress) need a QGuiApplication, because QPdfWriter lays text out with
// QFont. They never open a window, so the platform is "offscreen" unless the caller chose one: it needs
// no display server and cannot fail on a missing or stale DISPLAY. Every other command keeps a plain
// QCoreApplication, so they start as before and load no platform plugin. Qt sees no options (argc 1):
// QGuiApplication would take some for itself (e.g. --session, X11 session management).
std::unique_ptr<QCoreApplication> makeApplication(int& qtArgc, char** argv, const QString& command) {
  bool gui = false;
  for (const auto& c : reachstim::cli::commands()) {
    gui = gui || (c.needs_gui && command == c.name);
  }
  if (!gui) {
    return std::make_unique<QCoreApplication>(qtArgc, argv);
  }
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  // Qt's own notices (a missing XDG_RUNTIME_DIR at start, "QPainter::begin(): Returned false" beside our
  // error for an unwritable file) would break the one-line answer on stderr, so these commands drop
  // Qt's debug, info and warning messages; what went wrong is said by the command's error. Critical and
  // fatal messages still go out.
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (type == QtCriticalMsg || type == QtFatalMsg) {
      std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
    }
  });
  return std::make_unique<QGuiApplication>(qtArgc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  QStringList args;
  for (int i = 1; i < argc; ++i) {
    args << QString::fromLocal8Bit(argv[i]);
  }
  int qtArgc = 1;
  const auto app = makeApplication(qtArgc, argv, args.value(0));
  QCoreApplication::setApplicationName("reachstim-cli");
  reachstim::i18n::Translators translators;
  translators.install(reachstim::i18n::resolveLanguage("system", QLocale::system().uiLanguages()),
                      reachstim::i18n::Translators::QtTexts::English);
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
      reachstim::cli::CommandOptions options(command.name, reachstim::cli::usageLine(command), args);
      return command.run(options);
    }
  }
  return reachstim::cli::fail(name, "unknown command (try 'reachstim-cli help')");
}
