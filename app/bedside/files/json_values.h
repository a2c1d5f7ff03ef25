#pragma once
// The JSON values ReachStim's files are made of (Qt Core's JSON): vectors and matrices as arrays, an
// object read from a file with an error that names the file and what is wrong.

#include "engine/common/result.h"

#include <Eigen/Core>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>

namespace reachstim::bedside {

QJsonArray toJson(const Eigen::VectorXd& v);
QJsonArray toJsonRowMajor(const Eigen::MatrixXd& m);  // flat, row after row

// Reads a JSON object from a file; the error names the file and what is wrong.
Result<QJsonObject> readJsonObject(const QString& path);
// Reads a numeric array of exactly `size` entries (or any size when size < 0).
Result<Eigen::VectorXd> readVector(const QJsonObject& object, const QString& key, int size);

}  // namespace reachstim::bedside
