#include "app/storage/recording_lock.h"

#include <QFile>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace reachstim::storage {

namespace {

int openLockFile(const QString& databasePath) {
  const QByteArray path = QFile::encodeName(recordingLockPath(databasePath));
  return ::open(path.constData(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
}

}  // namespace

QString recordingLockPath(const QString& databasePath) {
  return databasePath + ".recorder-lock";
}

Result<RecordingLock> RecordingLock::shared(const QString& databasePath) {
  const int fd = openLockFile(databasePath);
  if (fd < 0) {
    return Error{"cannot create '" + recordingLockPath(databasePath).toStdString() +
                 "': " + std::strerror(errno)};
  }
  int rc = 0;
  while ((rc = ::flock(fd, LOCK_SH)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int err = errno;
    ::close(fd);
    return Error{"cannot lock '" + recordingLockPath(databasePath).toStdString() +
                 "': " + std::strerror(err)};
  }
  return RecordingLock(fd);
}

std::optional<RecordingLock> RecordingLock::tryExclusive(const QString& databasePath) {
  const int fd = openLockFile(databasePath);
  if (fd < 0) {
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  return RecordingLock(fd);
}

RecordingLock& RecordingLock::operator=(RecordingLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RecordingLock::~RecordingLock() {
  if (fd_ >= 0) {
    ::close(fd_);  // closing the descriptor releases the flock
  }
}

}  // namespace reachstim::storage
