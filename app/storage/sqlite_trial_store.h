#pragma once
// TrialStore on one SQLite file through Qt's QSQLITE driver.
//
// Durability: WAL journal with synchronous=NORMAL. A commit is appended to the -wal file with write(),
// so it is in the kernel's page cache when COMMIT returns and survives a killed or crashed process; it is
// not fsync'ed at every commit (that would be synchronous=FULL, one disk flush per batch). What an OS
// crash or a power cut can take is what was committed since the last sync of the WAL; makeDurable(),
// which the recorder calls once a second, runs a passive checkpoint that syncs the WAL and the database.
// With the recorder committing every 200 ms, a killed process loses at most the last uncommitted batch
// (< 0.2 s) and a power cut at most about one second. WAL also lets the GUI read while the recorder
// writes.
//
// Threads: the instance belongs to the thread that opened it (see TrialStore). Each open() makes its own
// connection, so several threads may each open the same file.

#include "app/storage/recording_lock.h"
#include "app/storage/trial_store.h"

#include <QSqlDatabase>
#include <QStringList>

#include <map>

namespace reachstim::storage {

enum class OpenMode {
  ReadWrite,  // creates the file if needed, upgrades the schema, marks dead recordings interrupted
  ReadOnly,   // changes nothing on disk; for checks and exports of files that must stay untouched
};

struct OpenOptions {
  OpenMode mode = OpenMode::ReadWrite;
  // > 0: PRAGMA max_page_count for this connection, i.e. a file that cannot grow beyond that many pages.
  // Tests and benchmarks use it to get "database or disk is full" without filling a disk.
  int max_page_count = 0;
  int target_version = -1;  // tests only: stop the migrations at this version (-1 = latest)
};

class SqliteTrialStore final : public TrialStore {
 public:
  // Calling thread becomes the owner; not RT-safe. A damaged, truncated or foreign file is refused and
  // left byte-identical; a read-only file or folder is refused in ReadWrite mode, with a message.
  static Result<std::unique_ptr<SqliteTrialStore>> open(const QString& path, const OpenOptions& options = {});
  ~SqliteTrialStore() override;

  // Owning thread; not RT-safe.
  Result<std::int64_t> addPatient(const Patient& patient) override;
  Result<std::optional<Patient>> patientByCode(const QString& code) override;
  Result<std::int64_t> addSession(const SessionInfo& session) override;
  Result<Patient> patientById(std::int64_t patientId) override;
  Result<std::vector<SessionInfo>> sessionsOf(std::int64_t patientId) override;
  Result<SessionInfo> sessionById(std::int64_t sessionId) override;
  Result<std::int64_t> addCalibration(const Calibration& calibration) override;
  Result<std::optional<Calibration>> lastGoodCalibration(std::int64_t patientId,
                                                         const QString& kind) override;
  Result<std::vector<Calibration>> calibrationsOf(std::int64_t sessionId) override;

  // Owning thread; not RT-safe.
  Result<std::int64_t> beginTrial(const TrialStart& start) override;
  Status appendTelemetry(std::int64_t trialId, std::span<const TelemetryRecord> samples,
                         std::span<const Event> events) override;
  Status finishTrial(std::int64_t trialId, const TrialEnd& end) override;
  Status makeDurable() override;
  Result<std::vector<TrialInfo>> trials(std::int64_t sessionId = 0) override;
  Result<TrialInfo> trialInfo(std::int64_t trialId) override;
  Result<trials::TrialRecord> loadTrial(std::int64_t trialId) override;

  // Owning thread; not RT-safe. The newest trial's id; an error when there is none.
  Result<std::int64_t> lastTrialId();
  // Owning thread; not RT-safe. PRAGMA integrity_check: {"ok"} or the problems found.
  Result<QStringList> integrityCheck();

  // Owning thread; RT-safe (plain reads).
  int schemaVersion() const { return version_; }
  // Trials this open() found running without a live recorder and marked interrupted.
  int recoveredTrials() const { return recovered_; }
  const QString& path() const { return path_; }

 private:
  SqliteTrialStore(QString path, QString connection);
  Status configure(const OpenOptions& options);
  Status recoverDeadRecordings();
  Result<std::pair<std::int64_t, std::int64_t>> nextSequence(std::int64_t trialId);

  QString path_;
  QString connection_;
  QSqlDatabase db_;
  bool registered_ = false;
  bool readOnly_ = false;
  int version_ = 0;
  int recovered_ = 0;
  // The shared recording lock is held while trials begun here are open.
  std::optional<RecordingLock> recordingLock_;
  int openTrials_ = 0;
  std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> nextSeq_;  // trial -> (sample, event)
};

}  // namespace reachstim::storage
