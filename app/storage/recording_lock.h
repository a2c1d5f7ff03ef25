#pragma once
// Tells a recording in progress from one whose process died. Every recorder holds a shared flock() on
// "<database>.recorder-lock" while its trial is open; the kernel drops it when the process ends, even
// by SIGKILL. Opening the database marks running trials interrupted only if it can take the lock
// exclusively, i.e. when no live recorder (in any process) holds it.

#include "app/storage/storage_types.h"

#include <QString>

#include <optional>

namespace reachstim::storage {

class RecordingLock {
 public:
  // Any thread; not RT-safe. Blocks only while a recovery holds the lock (a few milliseconds).
  static Result<RecordingLock> shared(const QString& databasePath);
  // Any thread; not RT-safe. std::nullopt while some recorder holds the lock (or it cannot be made).
  static std::optional<RecordingLock> tryExclusive(const QString& databasePath);

  RecordingLock(RecordingLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RecordingLock& operator=(RecordingLock&& other) noexcept;
  RecordingLock(const RecordingLock&) = delete;
  RecordingLock& operator=(const RecordingLock&) = delete;
  ~RecordingLock();

 private:
  explicit RecordingLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// Any thread; not RT-safe.
QString recordingLockPath(const QString& databasePath);

}  // namespace reachstim::storage
