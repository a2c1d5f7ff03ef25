#include "app/gui/session_records.h"

#include "app/bedside/files/calibration_json.h"
#include "app/storage/session_history.h"

namespace reachstim::gui {

SessionRecords::SessionRecords(const QString& path, QObject* parent) : QObject(parent), path_(path) {
  if (path_.isEmpty()) {
    problem_ = tr("no database file was chosen");
    return;
  }
  auto opened = storage::SqlTrialStore::open(path_);
  if (!opened) {
    problem_ = QString::fromStdString(opened.error());
    return;
  }
  store_ = std::move(opened.value());
  interrupted_ = store_->recoveredTrials();
}

SessionRecords::~SessionRecords() = default;

Result<bool> SessionRecords::startSession(const SessionForm& form) {
  if (!store_) {
    return Error{"the database is not open"};
  }
  const QString code = form.patientCode.trimmed();
  if (code.isEmpty()) {
    return Error{"a patient code is needed (a pseudonym, no name)"};
  }
  auto found = store_->patientByCode(code);
  if (!found) {
    return Error{found.error()};
  }
  const QDate today = QDate::currentDate();
  auto earlier = storage::sessionsBefore(*store_, code, today);
  if (!earlier) {
    return Error{earlier.error()};
  }
  storage::Patient patient;
  if (found->has_value()) {
    patient = **found;
  } else {
    patient.code = code;
    patient.notes = form.patientNotes.trimmed();
    auto id = store_->addPatient(patient);
    if (!id) {
      return Error{id.error()};
    }
    auto stored = store_->patientById(*id);
    if (!stored) {
      return Error{stored.error()};
    }
    patient = *stored;
  }
  storage::SessionInfo session;
  session.patient_id = patient.id;
  session.date = today;
  session.therapist = form.therapist.trimmed();
  session.exoskeleton_notes = form.exoskeletonNotes.trimmed();
  session.electrode_notes = form.electrodeNotes.trimmed();
  auto sessionId = store_->addSession(session);
  if (!sessionId) {
    return Error{sessionId.error()};
  }
  session.id = *sessionId;
  patient_ = patient;
  session_ = session;
  earlierSessions_ = *earlier;
  emit changed();
  return true;
}

Result<std::int64_t> SessionRecords::storeCalibration(const bedside::SetupResult& setup) {
  if (!store_) {
    return Error{"the database is not open"};
  }
  if (!session_) {
    return Error{"no session is open: choose the patient and start a session first"};
  }
  // Stored as good: the therapist finished the wizard with it.
  auto id = store_->addCalibration(bedside::storedCalibration(session_->id, setup));
  if (id) {
    emit changed();
  }
  return id;
}

Result<std::optional<storage::Calibration>> SessionRecords::lastGoodCalibration() {
  if (!store_ || !patient_) {
    return std::optional<storage::Calibration>();
  }
  return store_->lastGoodCalibration(patient_->id, kCalibrationKind);
}

Result<bedside::SetupResult> SessionRecords::loadLastGoodCalibration() {
  auto last = lastGoodCalibration();
  if (!last) {
    return Error{last.error()};
  }
  if (!last->has_value()) {
    return Error{"this patient has no good calibration yet"};
  }
  if ((*last)->format_version != kCalibrationFormat) {
    return Error{"calibration " + std::to_string((*last)->id) + " has format version " +
                 std::to_string((*last)->format_version) + ", this ReachStim reads " +
                 std::to_string(kCalibrationFormat)};
  }
  auto setup = bedside::calibrationFromJson((*last)->result);
  if (!setup) {
    return Error{"calibration " + std::to_string((*last)->id) + ": " + setup.error()};
  }
  return *setup;
}

storage::StoreFactory SessionRecords::recorderStore() const {
  return recorderStore_ ? recorderStore_ : storage::storeAt(path_);
}

}  // namespace reachstim::gui
