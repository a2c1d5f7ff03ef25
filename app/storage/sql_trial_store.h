#pragma once
// TrialStore on a SQLite file (Qt's QSQLITE driver) or on a PostgreSQL server shared by the clinic's
// workstations (QPSQL). open() takes a location: a path is a file, postgresql://USER[:PASSWORD]@HOST
// [:PORT]/DBNAME a server (store_location.h). Both have the same schema and migrations (schema.cpp) and the
// same SQL; what differs is how a connection is made, how a live recording is told from a dead one and
// how durable a commit is.
//
// SQLite file: WAL journal with synchronous=NORMAL. A commit is appended to the -wal file with write(),
// so it is in the kernel's page cache when COMMIT returns and survives a killed or crashed process; it is
// not fsync'ed at every commit (that would be synchronous=FULL, one disk flush per batch). What an OS
// crash or a power cut can take is what was committed since the last sync of the WAL; makeDurable(),
// which the recorder calls once a second, runs a passive checkpoint that syncs the WAL and the database.
// With the recorder committing every 200 ms, a killed process loses at most the last uncommitted batch
// (< 0.2 s) and a power cut at most about one second. WAL also lets the GUI read while the recorder
// writes. A running trial is alive while its process holds the shared flock (recording_lock.h).
//
// Server: a commit is durable when it returns (synchronous_commit=on). A running trial is alive while the
// connection that began it holds a session advisory lock keyed by the trial id; the server drops the lock
// with the connection, so a killed workstation's trial is marked interrupted by the next open anywhere.
// A lost connection is reopened at the next write (connectionLost()), the locks of the open trials are
// taken again, and a batch whose commit reached the server before the connection broke is not written
// twice.
//
// Threads: the instance belongs to the thread that opened it (see TrialStore). Each open() makes its own
// connection, so several threads may each open the same database.

#include "app/storage/recording_lock.h"
#include "app/storage/sql_helpers.h"
#include "app/storage/store_location.h"
#include "app/storage/trial_store.h"

#include <QSqlDatabase>
#include <QStringList>

#include <map>
#include <set>

namespace reachstim::storage {

enum class OpenMode {
  ReadWrite,  // creates the file (or the tables on the server) if needed, upgrades the schema, marks
              // dead recordings interrupted
  ReadOnly,   // changes nothing (the server session is read-only); for checks, exports and reports
};

struct OpenOptions {
  OpenMode mode = OpenMode::ReadWrite;
  // SQLite only. > 0: PRAGMA max_page_count for this connection, i.e. a file that cannot grow beyond that
  // many pages. Tests and benchmarks use it to get "database or disk is full" without filling a disk.
  int max_page_count = 0;
  int target_version = -1;  // tests only: stop the migrations at this version (-1 = latest)
};

class SqlTrialStore final : public TrialStore {
 public:
  // Calling thread becomes the owner; not RT-safe. A damaged, truncated or foreign file is refused and
  // left byte-identical; a read-only file or folder is refused in ReadWrite mode, with a message. A server
  // that cannot be reached, refuses the login or holds a newer schema is refused with a message.
  static Result<std::unique_ptr<SqlTrialStore>> open(const QString& location,
                                                     const OpenOptions& options = {});
  ~SqlTrialStore() override;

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
  bool connectionLost() const override { return connectionLost_; }
  Result<std::vector<TrialInfo>> trials(std::int64_t sessionId = 0) override;
  Result<TrialInfo> trialInfo(std::int64_t trialId) override;
  Result<trials::TrialRecord> loadTrial(std::int64_t trialId) override;

  // Owning thread; not RT-safe. The newest trial's id; an error when there is none.
  Result<std::int64_t> lastTrialId();
  // Owning thread; not RT-safe. {"ok"} or the problems found: PRAGMA integrity_check on a file; on the
  // server (which checks its own pages) that every table of the schema can be read.
  Result<QStringList> integrityCheck();

  // Owning thread; RT-safe (plain reads).
  int schemaVersion() const { return version_; }
  // Trials this open() found running without a live recorder and marked interrupted.
  int recoveredTrials() const { return recovered_; }
  // The location as given to open(); messages use displayLocation(path()), without a password.
  const QString& path() const { return path_; }

 private:
  // First key of every ReachStim advisory lock on the server ("RSTR"); the second is 0 for the schema
  // migration, else the trial id.
  static constexpr int kServerLockClass = 0x52535452;

  SqlTrialStore(QString path, QString connection);
  Status openFile();
  Status openSchema(const OpenOptions& options);
  Status recoverDeadRecordings();
  Result<std::pair<std::int64_t, std::int64_t>> nextSequence(std::int64_t trialId);
  Status writeTelemetry(std::int64_t trialId, std::pair<std::int64_t, std::int64_t> next,
                        std::span<const TelemetryRecord> samples, std::span<const Event> events);
  Status closeTrial(std::int64_t trialId, const TrialEnd& end);
  std::string quotedLocation() const;
  // Server only (server_store.cpp).
  Status connectServer();
  Status recoverDeadServerRecordings();
  Status lockTrial(std::int64_t trialId);
  void unlockTrial(std::int64_t trialId);
  Status setUpSession();
  Status reconnectIfLost();
  // Reads and single inserts: a server connection that broke meanwhile (a GUI open for hours across a
  // server restart) is reopened first, at the cost of one round trip.
  Status ensureConnected();
  void noteFailure();
  Result<bool> alreadyStored(std::int64_t trialId, std::size_t samples, std::size_t events);

  QString path_;
  QString connection_;
  Dialect dialect_ = Dialect::Sqlite;
  QSqlDatabase db_;
  bool connectionLost_ = false;
  bool reconnected_ = false;  // since the last successful append: a batch may already be on the server
  std::set<std::int64_t> lockedTrials_;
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
