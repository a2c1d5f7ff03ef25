#pragma once
// calibration.json: every set-up result, so a session can start from an earlier set-up
// (`reachstim-cli trial --calibration calibration.json`). Keys are a contract: `kinematics` is the object
// `reachstim-cli calibrate` prints; `stimulation` has one entry per muscle named as in the timeseries
// (biceps, deltoid_ant, deltoid_med, deltoid_post) with threshold_uC and max_uC.

#include "app/bedside/setup_result.h"
#include "app/storage/storage_types.h"

#include <QJsonObject>

namespace reachstim::bedside {

QJsonObject calibrationToJson(const bedside::SetupResult& setup);

// Reads calibration.json back (the controller design is recomputed from the stored shoulder model, so a
// stale or edited design can never disagree with its model). The error names the missing or bad key.
// The recorded poses and step response are not part of the file and stay empty.
Result<bedside::SetupResult> calibrationFromJson(const QJsonObject& object);
Result<bedside::SetupResult> readCalibrationFile(const QString& path);
// Writes calibrationToJson(setup) to `path` (indented); the error names the file.
Result<bool> writeCalibrationFile(const QString& path, const bedside::SetupResult& setup);

// How a set-up result is kept in the database (storage::Calibration): calibration.json's content under
// kind "setup", format 1, marked good. The GUI's wizard and `trial --db --patient` both store it so.
inline constexpr const char* kStoredCalibrationKind = "setup";
inline constexpr int kStoredCalibrationFormat = 1;
storage::Calibration storedCalibration(std::int64_t sessionId, const bedside::SetupResult& setup);

}  // namespace reachstim::bedside
