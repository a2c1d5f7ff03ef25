#include "app/storage/database_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <unistd.h>

#include <cstring>
#include <map>
#include <mutex>

namespace reachstim::storage {

namespace {

constexpr int kHeaderBytes = 100;             // the SQLite file header (sqlite.org/fileformat.html 1.3)
constexpr char kMagic[] = "SQLite format 3";  // followed by a NUL: 16 bytes

std::uint32_t bigEndian(const unsigned char* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    v = (v << 8) | p[i];
  }
  return v;
}

QString canonical(const QString& path) {
  const QFileInfo info(path);
  const QString dir = QFileInfo(info.absolutePath()).canonicalFilePath();
  return (dir.isEmpty() ? info.absolutePath() : dir) + "/" + info.fileName();
}

bool modeAllowsWriting(const QFileInfo& info) {
  return info.permissions() & (QFile::WriteOwner | QFile::WriteGroup | QFile::WriteOther);
}

std::mutex& openMutex() {
  static std::mutex m;
  return m;
}

std::map<QString, int>& openCounts() {
  static std::map<QString, int> counts;
  return counts;
}

}  // namespace

QString defaultDatabasePath() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) + "/ReachStim";
  QDir().mkpath(dir);
  const QString path = dir + "/reachstim.sqlite";
  // Before 0.1.0 the file lived in <AppDataLocation>, ~/.local/share/ReachStim/ReachStim (organisation and
  // application both named ReachStim). Moved once, with its journal files, so no recorded trial is left
  // behind; a file already in the new place is never overwritten.
  const QString old = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/reachstim.sqlite";
  if (old != path && QFileInfo::exists(old) && !QFileInfo::exists(path)) {
    for (const char* suffix : {"-wal", "-shm", "-journal", ""}) {  // the database itself last
      if (QFileInfo::exists(old + suffix)) {
        QFile::rename(old + suffix, path + suffix);
      }
    }
  }
  return path;
}

Status checkDatabaseHeader(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) {
    return Done{};
  }
  if (!info.isFile()) {
    return Error{"'" + path.toStdString() + "' is not a file"};
  }
  const qint64 size = info.size();
  if (size == 0) {
    return Done{};
  }
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{"cannot read '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  const QByteArray header = file.read(kHeaderBytes);
  file.close();
  const std::string name = "'" + path.toStdString() + "'";
  if (header.size() < 16 || std::memcmp(header.constData(), kMagic, 16) != 0) {
    return Error{name + " is not a SQLite database (damaged or another kind of file); it was left untouched"};
  }
  if (header.size() < kHeaderBytes) {
    return Error{name + " is truncated (" + std::to_string(size) + " bytes); it was left untouched"};
  }
  const auto* h = reinterpret_cast<const unsigned char*>(header.constData());
  std::uint32_t pageSize = bigEndian(h + 16, 2);
  if (pageSize == 1) {
    pageSize = 65536;
  }
  if (pageSize < 512 || (pageSize & (pageSize - 1)) != 0) {
    return Error{name + " has a damaged header (page size " + std::to_string(pageSize) +
                 "); it was left untouched"};
  }
  // With a WAL pending, the main file may legitimately lag behind (pages not yet checkpointed).
  const QFileInfo wal(path + "-wal");
  if (wal.exists() && wal.size() > 0) {
    return Done{};
  }
  const std::uint32_t pages = bigEndian(h + 28, 4);
  const bool pagesValid = pages > 0 && bigEndian(h + 24, 4) == bigEndian(h + 92, 4);
  if (size % pageSize != 0 || (pagesValid && static_cast<qint64>(pages) * pageSize > size)) {
    return Error{name + " is truncated (" + std::to_string(size) + " bytes, the header says " +
                 std::to_string(pages) + " pages of " + std::to_string(pageSize) +
                 "); it was left untouched"};
  }
  return Done{};
}

Status checkWritable(const QString& path) {
  const QFileInfo info(path);
  const QFileInfo dir(info.absolutePath());
  if (!dir.isDir()) {
    return Error{"folder '" + dir.filePath().toStdString() + "' does not exist or is not a folder"};
  }
  if (info.exists() && (!info.isWritable() || !modeAllowsWriting(info))) {
    return Error{"database '" + path.toStdString() + "' is read-only"};
  }
  if (!dir.isWritable() || !modeAllowsWriting(dir) ||
      ::access(QFile::encodeName(dir.absoluteFilePath()).constData(), W_OK) != 0) {
    return Error{"folder '" + dir.absoluteFilePath().toStdString() +
                 "' is read-only (SQLite keeps its write-ahead log beside the database)"};
  }
  return Done{};
}

Status OpenFiles::acquire(const QString& path) {
  std::lock_guard lock(openMutex());
  const QString key = canonical(path);
  int& count = openCounts()[key];
  if (count == 0) {
    if (auto checked = checkDatabaseHeader(path); !checked) {
      openCounts().erase(key);
      return checked;
    }
  }
  ++count;
  return Done{};
}

void OpenFiles::release(const QString& path) {
  std::lock_guard lock(openMutex());
  const QString key = canonical(path);
  auto it = openCounts().find(key);
  if (it != openCounts().end() && --it->second <= 0) {
    openCounts().erase(it);
  }
}

}  // namespace reachstim::storage
