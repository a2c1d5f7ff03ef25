#pragma once
// The options of one reachstim-cli command, parsed by QCommandLineParser, and how the command reads them.
// Options are spelled "--name" only: a value follows as the next argument (taken even when it starts
// with '-', so "--target -0.1,0.2,0.3" works) or after '='. Unknown options, single-dash words and
// arguments the command does not take are errors, so typos never pass. "-h"/"--help" prints the
// command's usage line and options on stdout, in the locale's language (translation context "Cli": the
// commands' files mark their option descriptions with QCoreApplication::translate("Cli", ...)).

#include "engine/common/result.h"

#include <Eigen/Core>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace reachstim::cli {

class CommandOptions {
 public:
  enum class Request { Run, Help };

  // command: its name in error lines; usage: its line in "reachstim-cli help" (the first line of --help);
  // arguments: those after the command name.
  CommandOptions(QString command, QString usage, QStringList arguments);

  const QString& command() const { return command_; }

  // Declarations, before parse(). valueName shows the value's form in --help ("FILE", "X,Y,Z").
  void addOption(const QString& name, const QString& valueName, const QString& description);
  void addFlag(const QString& name, const QString& description);
  // A word the command takes before or between its options (e.g. "check" in "db check").
  void addPositional(const QString& name, const QString& description);

  // For the command: parses, then the exit code when the command is done already (--help printed on
  // stdout: kExitOk; the one-line error on stderr: kExitBadInput), or nullopt to go on and run.
  std::optional<int> parse();
  // The parse itself; the error is the line parse() prints.
  Result<Request> parseArguments();
  QString helpText() const;

  // Getters, after parse(). Errors name the option.
  bool has(const QString& name) const;
  QString value(const QString& name, const QString& fallback = {}) const;
  // Every value of an option given more than once, in order.
  QStringList values(const QString& name) const;
  Result<QString> required(const QString& name) const;
  Result<double> number(const QString& name, double fallback) const;
  Result<double> requiredNumber(const QString& name) const;
  // "X,Y,Z" -> vector.
  Result<Eigen::Vector3d> triple(const QString& name) const;
  QStringList positional() const;

 private:
  struct Entry {
    QString left;  // "--name VALUE" as --help shows it
    QString description;
  };
  QString command_;
  QString usage_;
  QStringList arguments_;
  QCommandLineParser parser_;
  std::vector<Entry> options_;
  std::vector<Entry> positionals_;
  QStringList valueOptions_;  // "--name" of the options that take a value
};

// Parses "a,b,c" into three doubles; the error says what was wrong.
Result<Eigen::Vector3d> parseTriple(const QString& text);

}  // namespace reachstim::cli
