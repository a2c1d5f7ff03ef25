#pragma once
// Runs the built reachstim-cli as another program would and captures what it answers. For tests only.

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

namespace reachstim::testing {

struct CliRun {
  int exitCode = -1;  // -1: crashed or timed out
  QByteArray out, err;
  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

// Any program (pdfinfo, pdftoppm, ...), with its output captured.
// `environment`: the program's environment (default: this process's).
inline CliRun runProgram(const QString& program, const QStringList& args, int timeout_ms = 60000,
                         const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment()) {
  QProcess process;
  process.setProcessEnvironment(environment);
  process.start(program, args);
  CliRun run;
  if (!process.waitForFinished(timeout_ms)) {
    process.kill();
    process.waitForFinished();
    return run;
  }
  run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
  run.out = process.readAllStandardOutput();
  run.err = process.readAllStandardError();
  return run;
}

// This process's environment in the C locale: reachstim-cli's --help follows the locale
// (app/i18n/language.h), and the tests read its English.
inline QProcessEnvironment englishEnvironment() {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"LANGUAGE", "LANG", "LC_MESSAGES"}) {
    env.remove(name);
  }
  env.insert("LC_ALL", "C.UTF-8");
  return env;
}

inline CliRun runCli(const QStringList& args, int timeout_ms = 60000,
                     const QProcessEnvironment& environment = englishEnvironment()) {
  return runProgram(REACHSTIM_BINARY_DIR "/reachstim-cli", args, timeout_ms, environment);
}

}  // namespace reachstim::testing
