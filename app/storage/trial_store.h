#pragma once
// The narrow storage interface the application uses: patients, sessions, calibrations and trials.
// SqlTrialStore implements it on a SQLite file or on a PostgreSQL server; nothing above app/storage knows
// which (README.md in this folder).
//
// Threads: an instance belongs to the thread that opened it (Qt SQL connections may not cross threads);
// open one instance per thread. No method is real-time safe: they all do I/O.

#include "app/storage/storage_types.h"

#include <memory>
#include <optional>
#include <span>

namespace reachstim::storage {

class TrialStore {
 public:
  virtual ~TrialStore() = default;

  // Owning thread; not RT-safe. The code must be new; returns the patient id.
  virtual Result<std::int64_t> addPatient(const Patient& patient) = 0;
  // Owning thread; not RT-safe. std::nullopt when no patient has that code.
  virtual Result<std::optional<Patient>> patientByCode(const QString& code) = 0;
  // Owning thread; not RT-safe. Returns the session id.
  virtual Result<std::int64_t> addSession(const SessionInfo& session) = 0;
  // Owning thread; not RT-safe. An error names the id when there is no such patient.
  virtual Result<Patient> patientById(std::int64_t patientId) = 0;
  // Owning thread; not RT-safe. Sessions of one patient, oldest first.
  virtual Result<std::vector<SessionInfo>> sessionsOf(std::int64_t patientId) = 0;
  // Owning thread; not RT-safe. An error names the id when there is no such session.
  virtual Result<SessionInfo> sessionById(std::int64_t sessionId) = 0;
  // Owning thread; not RT-safe. Returns the calibration id.
  virtual Result<std::int64_t> addCalibration(const Calibration& calibration) = 0;
  // Owning thread; not RT-safe. The newest calibration of that kind marked good, over all the
  // patient's sessions; std::nullopt when there is none.
  virtual Result<std::optional<Calibration>> lastGoodCalibration(std::int64_t patientId,
                                                                 const QString& kind) = 0;
  // Owning thread; not RT-safe. Every calibration of one session, oldest first.
  virtual Result<std::vector<Calibration>> calibrationsOf(std::int64_t sessionId) = 0;

  // Owning thread; not RT-safe. Inserts the trial as running: until finishTrial() it reads as
  // "interrupted", so a process that dies leaves a detectable trial. Returns the trial id.
  virtual Result<std::int64_t> beginTrial(const TrialStart& start) = 0;
  // Owning thread; not RT-safe. Appends samples and events (numbered on from the ones already stored) in
  // one transaction: either all of them are stored or none.
  virtual Status appendTelemetry(std::int64_t trialId, std::span<const TelemetryRecord> samples,
                                 std::span<const Event> events) = 0;
  // Owning thread; not RT-safe. Stores the movements and the outcome and closes the trial, in one
  // transaction.
  virtual Status finishTrial(std::int64_t trialId, const TrialEnd& end) = 0;
  // Owning thread; not RT-safe. Makes what is committed survive a power cut (the recorder calls it once a
  // second; commits alone already survive a killed process).
  virtual Status makeDurable() = 0;
  // Owning thread; RT-safe (a plain read). True after a call failed because the connection to a server
  // broke: the next call reconnects, so the failure may pass (a file's failures do not).
  virtual bool connectionLost() const { return false; }

  // Owning thread; not RT-safe. All trials (sessionId = 0) or those of one session, in id order.
  virtual Result<std::vector<TrialInfo>> trials(std::int64_t sessionId = 0) = 0;
  // Owning thread; not RT-safe. An error names the id when there is no such trial.
  virtual Result<TrialInfo> trialInfo(std::int64_t trialId) = 0;
  // Owning thread; not RT-safe. The whole trial as the report writers take it.
  virtual Result<trials::TrialRecord> loadTrial(std::int64_t trialId) = 0;
};

}  // namespace reachstim::storage
