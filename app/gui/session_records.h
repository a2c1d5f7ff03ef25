#pragma once
// The GUI's view of the database (app/storage): the file is opened once at start (the migrations it lacks
// run, trials of a dead earlier run are marked interrupted), and the TrialStore calls the header, the
// session dialog and the set-up need are wrapped here: pick or create a patient by pseudonymised code,
// start a session, store the wizard's result as a versioned calibration (the calibration.json content,
// app/bedside/files/calibration_json.h) and read the patient's last good one back. No widget here, so tests
// drive it directly.
//
// A file that cannot be opened (damaged, foreign, read-only, from a newer ReachStim) is never written:
// the records stay closed, problem() says why, and the application runs without recording.
//
// Threading: GUI thread only (the store's Qt SQL connection belongs to it). The recorder opens its own
// connection on its own thread through recorderStore().

#include "app/bedside/files/calibration_json.h"
#include "app/bedside/setup_result.h"
#include "app/storage/recorder.h"
#include "app/storage/sql_trial_store.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace reachstim::gui {

// What the session dialog asks for. The date is today's.
struct SessionForm {
  QString patientCode;   // pseudonymised code; a new code creates the patient
  QString patientNotes;  // optional free text, stored with a new patient
  QString therapist;
  QString exoskeletonNotes;  // fit, spring setting, strap positions
  QString electrodeNotes;    // electrode sizes and placement
};

class SessionRecords : public QObject {
  Q_OBJECT
 public:
  static constexpr const char* kCalibrationKind = bedside::kStoredCalibrationKind;
  static constexpr int kCalibrationFormat = bedside::kStoredCalibrationFormat;

  // GUI thread; not RT-safe. Opens `path` read-write; an empty path means no database (nothing recorded).
  explicit SessionRecords(const QString& path, QObject* parent = nullptr);
  ~SessionRecords() override;

  // GUI thread.
  bool isOpen() const { return store_ != nullptr; }
  const QString& path() const { return path_; }
  // GUI thread. Why the file is not open (empty while it is); the file itself was left untouched.
  const QString& problem() const { return problem_; }
  // GUI thread. Trials of an earlier run that this start found cut off and marked interrupted (kept).
  int interruptedTrials() const { return interrupted_; }

  // GUI thread; not RT-safe. Finds the patient by code or creates it (with the notes), then adds a session
  // of today. An error leaves the previous patient and session current.
  Result<bool> startSession(const SessionForm& form);
  const std::optional<storage::Patient>& patient() const { return patient_; }
  const std::optional<storage::SessionInfo>& session() const { return session_; }
  // GUI thread. How many sessions of the current patient came before the current one's date.
  int earlierSessions() const { return earlierSessions_; }
  std::int64_t sessionId() const { return session_ ? session_->id : 0; }

  // GUI thread; not RT-safe. Stores the set-up as a good calibration of the current session; returns its
  // id. An error when no session is open.
  Result<std::int64_t> storeCalibration(const bedside::SetupResult& setup);
  // GUI thread; not RT-safe. The current patient's newest good calibration (over all sessions), read back
  // as `trial --calibration` reads calibration.json; std::nullopt when there is none.
  Result<std::optional<storage::Calibration>> lastGoodCalibration();
  Result<bedside::SetupResult> loadLastGoodCalibration();

  // GUI thread. What the recorder opens on its own thread (by default this file, read-write).
  storage::StoreFactory recorderStore() const;
  // GUI thread; for tests: the recorder opens this instead (e.g. a store that fails its writes).
  void setRecorderStore(storage::StoreFactory factory) { recorderStore_ = std::move(factory); }
  // GUI thread. The GUI thread's store (null when not open).
  storage::TrialStore* store() { return store_.get(); }

 signals:
  // GUI thread. The patient, the session or the stored calibrations changed.
  void changed();

 private:
  QString path_;
  QString problem_;
  int interrupted_ = 0;
  std::unique_ptr<storage::SqlTrialStore> store_;
  std::optional<storage::Patient> patient_;
  std::optional<storage::SessionInfo> session_;
  int earlierSessions_ = 0;
  storage::StoreFactory recorderStore_;
};

}  // namespace reachstim::gui
