#include "app/cli/calibration_json.h"

#include "app/cli/cli_output.h"
#include "app/cli/kinematics_json.h"

#include <QJsonArray>

namespace reachstim::cli {

namespace {

QJsonArray joints(const JointArray& a) {
  return {a[0], a[1], a[2]};
}

}  // namespace

QJsonObject calibrationToJson(const session::SetupResult& setup) {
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

}  // namespace reachstim::cli
