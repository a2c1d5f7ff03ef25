#include "app/cli/cli_args.h"

#include <cmath>

namespace reachstim::cli {

Result<CliArgs> CliArgs::parse(const QStringList& args, const QSet<QString>& flags) {
  CliArgs parsed;
  for (int i = 0; i < args.size(); ++i) {
    const QString& arg = args[i];
    if (!arg.startsWith("--") || arg.size() < 3) {
      return Error{"unexpected argument '" + arg.toStdString() + "'"};
    }
    const QString name = arg.mid(2);
    if (flags.contains(name)) {
      parsed.values_.insert(name, QStringLiteral("1"));
      continue;
    }
    if (i + 1 >= args.size()) {
      return Error{"option --" + name.toStdString() + " needs a value"};
    }
    parsed.values_.insert(name, args[++i]);
  }
  return parsed;
}

bool CliArgs::has(const QString& name) const {
  return values_.contains(name);
}

QString CliArgs::value(const QString& name, const QString& fallback) const {
  return values_.value(name, fallback);
}

Result<QString> CliArgs::required(const QString& name) const {
  if (!values_.contains(name)) {
    return Error{"missing required option --" + name.toStdString()};
  }
  return values_.value(name);
}

Result<double> CliArgs::number(const QString& name, double fallback) const {
  if (!values_.contains(name)) {
    return fallback;
  }
  return requiredNumber(name);
}

Result<double> CliArgs::requiredNumber(const QString& name) const {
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

Result<Eigen::Vector3d> CliArgs::triple(const QString& name) const {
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

QStringList CliArgs::unknown(const QSet<QString>& known) const {
  QStringList result;
  for (auto it = values_.keyBegin(); it != values_.keyEnd(); ++it) {
    if (!known.contains(*it)) {
      result << "--" + *it;
    }
  }
  return result;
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
