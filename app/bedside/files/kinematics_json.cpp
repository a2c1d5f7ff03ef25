#include "app/bedside/files/kinematics_json.h"

#include "app/bedside/files/json_values.h"
#include "engine/common/c_format.h"

#include <QJsonArray>

#include <cmath>
#include <cstdio>

namespace reachstim::bedside {
namespace {

// A segment longer than this is a unit mistake (mm or cm for m), not an arm.
constexpr double kMaxSegmentLength = 2.0;  // m

Result<double> readNumber(const QJsonObject& object, const char* key) {
  const QJsonValue value = object.value(QLatin1String(key));
  if (value.isUndefined()) {
    return Error{std::string("missing number '") + key + "'"};
  }
  if (!value.isDouble() || !std::isfinite(value.toDouble())) {
    return Error{std::string("'") + key + "' is not a finite number"};
  }
  return value.toDouble();
}

Result<double> readLength(const QJsonObject& object, const char* key) {
  auto length = readNumber(object, key);
  if (length && !(*length > 0.0 && *length <= kMaxSegmentLength)) {
    char text[96];
    formatC(text, sizeof text, "'%s' must be a length in metres in (0, %g], got %g", key, kMaxSegmentLength,
            *length);
    return Error{text};
  }
  return length;
}

}  // namespace

QJsonObject kinematicsToJson(const KinematicParams& params) {
  return QJsonObject{{"l_u", params.arm.l_u},
                     {"l_f", params.arm.l_f},
                     {"phi_f", params.arm.phi_f},
                     {"euler", toJson(params.tracker.euler)},
                     {"R_k", toJsonRowMajor(params.tracker.rotation())},
                     {"t_k", toJson(params.tracker.t_k)}};
}

QJsonObject kinematicsToJson(const PoseCalibrationResult& result) {
  QJsonObject object = kinematicsToJson(result.params);
  object["rms_m"] = result.rms_m;
  object["std_error"] = toJson(result.std_error);
  object["iterations"] = result.iterations;
  return object;
}

Result<KinematicParams> kinematicsFromJson(const QJsonObject& object) {
  auto l_u = readLength(object, "l_u");
  auto l_f = readLength(object, "l_f");
  auto phi_f = readNumber(object, "phi_f");
  auto euler = readVector(object, "euler", 3);
  auto t_k = readVector(object, "t_k", 3);
  for (const std::string* error :
       {&l_u.error(), &l_f.error(), &phi_f.error(), &euler.error(), &t_k.error()}) {
    if (!error->empty()) {
      return Error{"kinematic parameters: " + *error};
    }
  }
  KinematicParams params;
  params.arm = {*l_u, *l_f, *phi_f};
  params.tracker.euler = *euler;
  params.tracker.t_k = *t_k;
  return params;
}

Result<KinematicParams> readKinematicsFile(const QString& path) {
  auto object = readJsonObject(path);
  if (!object) {
    return Error{object.error()};
  }
  auto params = kinematicsFromJson(*object);
  if (!params) {
    return Error{"'" + path.toStdString() + "': " + params.error()};
  }
  return params;
}

}  // namespace reachstim::bedside
