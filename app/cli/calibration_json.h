#pragma once
// calibration.json: every set-up result, so a session can start from an earlier set-up
// (`reachstim-cli trial --calibration calibration.json`). Keys are a contract: `kinematics` is the object
// `reachstim-cli calibrate` prints; `stimulation` has one entry per muscle named as in the timeseries
// (biceps, deltoid_ant, deltoid_med, deltoid_post) with threshold_uC and max_uC.

#include "app/session/setup_result.h"

#include <QJsonObject>

namespace reachstim::cli {

QJsonObject calibrationToJson(const session::SetupResult& setup);

}  // namespace reachstim::cli
