#pragma once
// How every reachstim-cli command answers: JSON on stdout, or one line on stderr and exit code 2.

#include "engine/common/result.h"

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <string>

namespace reachstim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

// Prints the object as indented JSON on stdout; returns kExitOk.
int printJson(const QJsonObject& object);
// Prints "reachstim-cli <command>: <message>" on one line to stderr; returns kExitBadInput.
int fail(const QString& command, const std::string& message);

QJsonArray toJson(const Eigen::VectorXd& v);
QJsonArray toJsonRowMajor(const Eigen::MatrixXd& m);  // flat, row after row

// Reads a JSON object from a file; the error names the file and what is wrong.
Result<QJsonObject> readJsonObject(const QString& path);
// Reads a numeric array of exactly `size` entries (or any size when size < 0).
Result<Eigen::VectorXd> readVector(const QJsonObject& object, const QString& key, int size);

}  // namespace reachstim::cli
