#pragma once
// How every reachstim-cli command answers: JSON on stdout, or one line on stderr and exit code 2.

#include "app/bedside/files/json_values.h"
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

// The JSON value helpers every command uses live beside calibration.json (app/bedside/files).
using bedside::readJsonObject;
using bedside::readVector;
using bedside::toJson;
using bedside::toJsonRowMajor;

}  // namespace reachstim::cli
