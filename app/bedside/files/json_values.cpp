#include "app/bedside/files/json_values.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace reachstim::bedside {

QJsonArray toJson(const Eigen::VectorXd& v) {
  QJsonArray array;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    array.append(v[i]);
  }
  return array;
}

QJsonArray toJsonRowMajor(const Eigen::MatrixXd& m) {
  QJsonArray array;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      array.append(m(r, c));
    }
  }
  return array;
}

Result<QJsonObject> readJsonObject(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{"cannot read '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    return Error{"'" + path.toStdString() + "' is not valid JSON: " + parseError.errorString().toStdString() +
                 " at offset " + std::to_string(parseError.offset)};
  }
  if (!doc.isObject()) {
    return Error{"'" + path.toStdString() + "' must contain a JSON object"};
  }
  return doc.object();
}

Result<Eigen::VectorXd> readVector(const QJsonObject& object, const QString& key, int size) {
  if (!object.contains(key) || !object.value(key).isArray()) {
    return Error{"missing numeric array '" + key.toStdString() + "'"};
  }
  const QJsonArray array = object.value(key).toArray();
  if (size >= 0 && array.size() != size) {
    return Error{"'" + key.toStdString() + "' needs " + std::to_string(size) + " numbers, has " +
                 std::to_string(array.size())};
  }
  Eigen::VectorXd v(array.size());
  for (int i = 0; i < array.size(); ++i) {
    if (!array[i].isDouble() || !std::isfinite(array[i].toDouble())) {
      return Error{"'" + key.toStdString() + "' entry " + std::to_string(i) + " is not a finite number"};
    }
    v[i] = array[i].toDouble();
  }
  return v;
}

}  // namespace reachstim::bedside
