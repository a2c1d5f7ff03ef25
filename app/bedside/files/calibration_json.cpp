#include "app/bedside/files/calibration_json.h"

#include "app/bedside/files/json_values.h"
#include "app/bedside/files/kinematics_json.h"
#include "engine/safety/supervisor.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace reachstim::bedside {

namespace {

QJsonArray joints(const JointArray& a) {
  return {a[0], a[1], a[2]};
}

}  // namespace

QJsonObject calibrationToJson(const bedside::SetupResult& setup) {
  QJsonObject stimulation;
  for (Muscle m : kAllMuscles) {
    const auto& c = muscle(setup.stimulation, m);
    stimulation[QString::fromUtf8(name(m).data())] =
        QJsonObject{{"threshold_uC", c.threshold_uC}, {"max_uC", c.max_uC}};
  }
  const auto& fit = setup.shoulder.fit;
  const auto& design = setup.shoulder.design;
  QJsonArray poles;
  for (const auto& p : design.closed_loop_poles) {
    poles.append(QJsonArray{p.real(), p.imag()});
  }
  return QJsonObject{
      {"kinematics", kinematicsToJson(setup.kinematics)},
      {"stimulation", stimulation},
      {"shoulder_model", QJsonObject{{"b0", fit.model.b0},
                                     {"a1", fit.model.a1},
                                     {"a2", fit.model.a2},
                                     {"delay", fit.model.delay},
                                     {"fit_percent", fit.fit_percent}}},
      {"shoulder_controller", QJsonObject{{"R_bar", toJson(design.R_bar)},
                                          {"S", toJson(design.S)},
                                          {"T", toJson(design.T)},
                                          {"closed_loop_poles", poles}}},
      {"poses", QJsonObject{{"rest", joints(setup.rest)}, {"mouth", joints(setup.mouth)}}},
      {"setup_duration_s", setup.duration_s},
  };
}

namespace {

Result<double> number(const QJsonObject& o, const char* key, const std::string& where) {
  const QJsonValue v = o.value(key);
  if (!v.isDouble() || !std::isfinite(v.toDouble())) {
    return Error{where + "." + key + " must be a finite number"};
  }
  return v.toDouble();
}

Result<JointArray> pose(const QJsonObject& poses, const char* key) {
  auto v = readVector(poses, key, 3);
  if (!v) {
    return Error{"poses." + std::string(key) + ": " + v.error()};
  }
  return JointArray{(*v)[0], (*v)[1], (*v)[2]};
}

}  // namespace

Result<bedside::SetupResult> calibrationFromJson(const QJsonObject& object) {
  bedside::SetupResult setup;
  auto kinematics = kinematicsFromJson(object.value("kinematics").toObject());
  if (!kinematics) {
    return Error{"kinematics: " + kinematics.error()};
  }
  setup.kinematics.params = *kinematics;
  auto rms = number(object.value("kinematics").toObject(), "rms_m", "kinematics");
  if (!rms || *rms < 0) {
    return Error{!rms ? rms.error() : "kinematics.rms_m must not be negative"};
  }
  setup.kinematics.rms_m = *rms;

  const QJsonObject stimulation = object.value("stimulation").toObject();
  for (Muscle m : kAllMuscles) {
    const std::string where = "stimulation." + std::string(name(m));
    const QJsonObject entry = stimulation.value(QString::fromUtf8(name(m).data())).toObject();
    auto threshold = number(entry, "threshold_uC", where);
    auto max = number(entry, "max_uC", where);
    if (!threshold || !max) {
      return Error{!threshold ? threshold.error() : max.error()};
    }
    // Above the stimulator's limit the file is damaged or edited: refused, never clamped.
    if (*threshold < 0 || *max <= *threshold || *max > kDeviceMaxChargeUC) {
      return Error{where + " needs 0 <= threshold_uC < max_uC <= 63.5 (the device's 127 mA x 500 us)"};
    }
    setup.stimulation[index(m)] = MuscleCalibration{*threshold, *max};
  }

  const QJsonObject model = object.value("shoulder_model").toObject();
  auto b0 = number(model, "b0", "shoulder_model");
  auto a1 = number(model, "a1", "shoulder_model");
  auto a2 = number(model, "a2", "shoulder_model");
  auto delay = number(model, "delay", "shoulder_model");
  auto fitPercent = number(model, "fit_percent", "shoulder_model");
  if (!b0 || !a1 || !a2 || !delay || !fitPercent) {
    return Error{!b0      ? b0.error()
                 : !a1    ? a1.error()
                 : !a2    ? a2.error()
                 : !delay ? delay.error()
                          : fitPercent.error()};
  }
  if (*delay < 0 || *delay != std::floor(*delay)) {
    return Error{"shoulder_model.delay must be a whole number of samples"};
  }
  setup.shoulder.fit.model = {*b0, *a1, *a2, static_cast<int>(*delay)};
  setup.shoulder.fit.fit_percent = *fitPercent;
  auto design = control::designPolePlacement(setup.shoulder.fit.model);
  if (!design) {
    return Error{"shoulder_model: " + design.error()};
  }
  setup.shoulder.design = *design;

  const QJsonObject poses = object.value("poses").toObject();
  auto rest = pose(poses, "rest");
  auto mouth = pose(poses, "mouth");
  if (!rest || !mouth) {
    return Error{!rest ? rest.error() : mouth.error()};
  }
  setup.rest = *rest;
  setup.mouth = *mouth;
  setup.duration_s = 0.0;  // nothing was set up in this session
  return setup;
}

Result<bedside::SetupResult> readCalibrationFile(const QString& path) {
  auto object = readJsonObject(path);
  if (!object) {
    return Error{object.error()};
  }
  auto setup = calibrationFromJson(*object);
  if (!setup) {
    return Error{"'" + path.toStdString() + "': " + setup.error()};
  }
  return setup;
}

Result<bool> writeCalibrationFile(const QString& path, const bedside::SetupResult& setup) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      file.write(QJsonDocument(calibrationToJson(setup)).toJson(QJsonDocument::Indented)) < 0 ||
      !file.flush()) {
    return Error{"cannot write '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  return true;
}

storage::Calibration storedCalibration(std::int64_t sessionId, const bedside::SetupResult& setup) {
  storage::Calibration calibration;
  calibration.session_id = sessionId;
  calibration.kind = kStoredCalibrationKind;
  calibration.format_version = kStoredCalibrationFormat;
  calibration.good = true;
  calibration.result = calibrationToJson(setup);
  return calibration;
}

}  // namespace reachstim::bedside
