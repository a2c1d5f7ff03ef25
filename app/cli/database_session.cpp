#include "app/cli/database_session.h"

#include "app/bedside/files/calibration_json.h"
#include "app/storage/session_history.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/store_location.h"

namespace reachstim::cli {

Result<int> earlierSessionCount(const QString& databasePath, const QString& code, const QDate& date) {
  const auto fail = [&](const std::string& what) {
    return Error{"database '" + storage::displayLocation(databasePath).toStdString() + "': " + what};
  };
  auto store = storage::SqlTrialStore::open(databasePath);
  if (!store) {
    return fail(store.error());
  }
  auto earlier = storage::sessionsBefore(**store, code, date);
  if (!earlier) {
    return fail(earlier.error());
  }
  return *earlier;
}

Result<std::int64_t> storeCliSession(const QString& databasePath, const CliSession& session,
                                     const bedside::SetupResult& setup) {
  const auto fail = [&](const std::string& what) {
    return Error{"database '" + storage::displayLocation(databasePath).toStdString() + "': " + what};
  };
  auto store = storage::SqlTrialStore::open(databasePath);
  if (!store) {
    return fail(store.error());
  }
  auto found = (*store)->patientByCode(session.patient_code);
  if (!found) {
    return fail(found.error());
  }
  std::int64_t patientId = 0;
  if (found->has_value()) {
    patientId = (*found)->id;
  } else {
    storage::Patient patient;
    patient.code = session.patient_code;
    auto added = (*store)->addPatient(patient);
    if (!added) {
      // Another workstation may have added the same code meanwhile (codes are unique in the database).
      auto again = (*store)->patientByCode(session.patient_code);
      if (!again || !again->has_value()) {
        return fail(added.error());
      }
      added = (*again)->id;
    }
    patientId = *added;
  }
  storage::SessionInfo info;
  info.patient_id = patientId;
  info.date = session.date.isValid() ? session.date : QDate::currentDate();
  info.therapist = "reachstim-cli";
  info.exoskeleton_notes = "virtual patient " + session.subject;
  auto sessionId = (*store)->addSession(info);
  if (!sessionId) {
    return fail(sessionId.error());
  }
  if (auto calibration = (*store)->addCalibration(bedside::storedCalibration(*sessionId, setup));
      !calibration) {
    return fail(calibration.error());
  }
  return *sessionId;
}

}  // namespace reachstim::cli
