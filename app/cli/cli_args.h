#pragma once
// Command-line options of reachstim-cli: "--name value" pairs and "--flag" switches.

#include "engine/common/result.h"

#include <Eigen/Core>
#include <QMap>
#include <QSet>
#include <QString>
#include <QStringList>

namespace reachstim::cli {

class CliArgs {
 public:
  // flags: the options that take no value. Unknown "--x" options followed by a value are kept.
  static Result<CliArgs> parse(const QStringList& args, const QSet<QString>& flags = {});

  bool has(const QString& name) const;
  QString value(const QString& name, const QString& fallback = {}) const;
  // The value of a required option, or an error naming the missing option.
  Result<QString> required(const QString& name) const;
  Result<double> number(const QString& name, double fallback) const;
  Result<double> requiredNumber(const QString& name) const;
  // "X,Y,Z" -> vector; the error names the option.
  Result<Eigen::Vector3d> triple(const QString& name) const;
  // Options given that are not in `known`: typos must not pass silently.
  QStringList unknown(const QSet<QString>& known) const;

 private:
  QMap<QString, QString> values_;
};

// Parses "a,b,c" into three doubles; the error says what was wrong.
Result<Eigen::Vector3d> parseTriple(const QString& text);

}  // namespace reachstim::cli
