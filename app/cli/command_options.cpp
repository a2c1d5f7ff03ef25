#include "app/cli/command_options.h"

#include "app/cli/cli_output.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace reachstim::cli {

namespace {

const QString kHelp = QStringLiteral("help");

// How an unknown option was typed. QCommandLineParser reports a single-dash word ("-out") letter by
// letter, as compacted short options; the error shows the word as given instead.
QString spelledAsGiven(const QString& name, const QStringList& arguments) {
  if (name.size() == 1) {
    for (const QString& a : arguments) {
      if (a.size() > 1 && a.startsWith('-') && !a.startsWith(QStringLiteral("--")) && a.contains(name)) {
        return a;
      }
    }
  }
  return "--" + name;
}

}  // namespace

CommandOptions::CommandOptions(QString command, QString usage, QStringList arguments)
    : command_(std::move(command)), usage_(std::move(usage)), arguments_(std::move(arguments)) {
  // No short options but -h, so every other single-dash word is refused (the options are "--" only).
  parser_.setSingleDashWordOptionMode(QCommandLineParser::ParseAsCompactedShortOptions);
  parser_.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
  parser_.addOption(QCommandLineOption(QStringList{QStringLiteral("h"), kHelp}));
}

void CommandOptions::addOption(const QString& name, const QString& valueName, const QString& description) {
  parser_.addOption(QCommandLineOption(name, description, valueName));
  options_.push_back({"--" + name + " " + valueName, description});
  valueOptions_ << "--" + name;
}

void CommandOptions::addFlag(const QString& name, const QString& description) {
  parser_.addOption(QCommandLineOption(name, description));
  options_.push_back({"--" + name, description});
}

void CommandOptions::addPositional(const QString& name, const QString& description) {
  parser_.addPositionalArgument(name, description);
  positionals_.push_back({name, description});
}

Result<CommandOptions::Request> CommandOptions::parseArguments() {
  // QCommandLineParser takes the first argument for the program's name.
  if (!parser_.parse(QStringList{"reachstim-cli " + command_} + arguments_)) {
    QStringList unknown;
    for (const QString& name : parser_.unknownOptionNames()) {
      if (const QString spelled = spelledAsGiven(name, arguments_); !unknown.contains(spelled)) {
        unknown << spelled;
      }
    }
    if (!unknown.isEmpty()) {
      return Error{"unknown option " + unknown.join(", ").toStdString()};
    }
    // A value option lacks its value only at the end: anywhere else it takes the next argument.
    if (const QString last = arguments_.value(arguments_.size() - 1); valueOptions_.contains(last)) {
      return Error{"option " + last.toStdString() + " needs a value"};
    }
    QString text = parser_.errorText();  // e.g. "Unexpected value after '--realtime'."
    if (text.endsWith('.')) {
      text.chop(1);
    }
    return Error{(text.left(1).toLower() + text.mid(1)).toStdString()};
  }
  if (parser_.isSet(kHelp)) {
    return Request::Help;
  }
  const QStringList words = parser_.positionalArguments();
  if (words.size() > static_cast<qsizetype>(positionals_.size())) {
    return Error{"unexpected argument '" + words[static_cast<qsizetype>(positionals_.size())].toStdString() +
                 "'"};
  }
  return Request::Run;
}

std::optional<int> CommandOptions::parse() {
  auto request = parseArguments();
  if (!request) {
    return fail(command_, request.error());
  }
  if (*request == Request::Help) {
    const QByteArray text = helpText().toUtf8();
    std::fwrite(text.constData(), 1, static_cast<size_t>(text.size()), stdout);
    std::fflush(stdout);
    return kExitOk;
  }
  return std::nullopt;
}

QString CommandOptions::helpText() const {
  std::vector<Entry> options = options_;
  options.push_back(
      {QStringLiteral("-h, --help"), QCoreApplication::translate("Cli", "print these options and exit")});
  qsizetype width = 0;
  for (const auto& list : {positionals_, options}) {
    for (const Entry& e : list) {
      width = std::max(width, e.left.size());
    }
  }
  // The usage line of "reachstim-cli help" is "<synopsis>   <summary>": here one line each.
  const qsizetype gap = usage_.indexOf(QStringLiteral("  "));
  QString text = QCoreApplication::translate("Cli", "usage: reachstim-cli %1").arg(usage_.left(gap)) + "\n";
  if (gap >= 0) {
    text += usage_.mid(gap).trimmed() + "\n";
  }
  const auto section = [&](const QString& title, const std::vector<Entry>& entries) {
    if (!entries.empty()) {
      text += "\n" + title + "\n";
      for (const Entry& e : entries) {
        text += "  " + e.left.leftJustified(width + 2) + e.description + "\n";
      }
    }
  };
  section(QCoreApplication::translate("Cli", "arguments:"), positionals_);
  section(QCoreApplication::translate("Cli", "options:"), options);
  return text;
}

bool CommandOptions::has(const QString& name) const {
  return parser_.isSet(name);
}

QString CommandOptions::value(const QString& name, const QString& fallback) const {
  return parser_.isSet(name) ? parser_.value(name) : fallback;
}

QStringList CommandOptions::values(const QString& name) const {
  return parser_.values(name);
}

Result<QString> CommandOptions::required(const QString& name) const {
  if (!parser_.isSet(name)) {
    return Error{"missing required option --" + name.toStdString()};
  }
  return parser_.value(name);
}

Result<double> CommandOptions::number(const QString& name, double fallback) const {
  if (!parser_.isSet(name)) {
    return fallback;
  }
  return requiredNumber(name);
}

Result<double> CommandOptions::requiredNumber(const QString& name) const {
  auto text = required(name);
  if (!text) {
    return Error{text.error()};
  }
  bool ok = false;
  const double v = text->toDouble(&ok);
  if (!ok || !std::isfinite(v)) {
    return Error{"option --" + name.toStdString() + " needs a finite number, got '" + text->toStdString() +
                 "'"};
  }
  return v;
}

Result<Eigen::Vector3d> CommandOptions::triple(const QString& name) const {
  auto text = required(name);
  if (!text) {
    return Error{text.error()};
  }
  auto v = parseTriple(*text);
  if (!v) {
    return Error{"option --" + name.toStdString() + ": " + v.error()};
  }
  return v;
}

QStringList CommandOptions::positional() const {
  return parser_.positionalArguments();
}

Result<Eigen::Vector3d> parseTriple(const QString& text) {
  const QStringList parts = text.split(',');
  if (parts.size() != 3) {
    return Error{"expected three comma-separated numbers, got '" + text.toStdString() + "'"};
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    bool ok = false;
    v[i] = parts[i].trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v[i])) {
      return Error{"'" + parts[i].toStdString() + "' is not a finite number"};
    }
  }
  return v;
}

}  // namespace reachstim::cli
