#include "app/cli/stored_database.h"

#include "app/storage/schema.h"
#include "app/storage/store_location.h"

#include <QFileInfo>

namespace reachstim::cli {

Result<std::unique_ptr<storage::SqlTrialStore>> openDatabaseForReading(const QString& path) {
  if (!storage::mayExist(path)) {
    return Error{"no database at '" + path.toStdString() + "'"};
  }
  storage::OpenOptions options;
  options.mode = storage::OpenMode::ReadOnly;
  auto store = storage::SqlTrialStore::open(path, options);
  if (!store) {
    return Error{store.error()};
  }
  if ((*store)->schemaVersion() < storage::kLatestSchemaVersion) {
    return Error{"'" + storage::displayLocation(path).toStdString() + "' has the old schema version " +
                 std::to_string((*store)->schemaVersion()) +
                 "; open it once read-write (e.g. reachstim-cli export) to upgrade"};
  }
  return std::move(store.value());
}

bool isDatabaseFile(const QString& output, const QString& database) {
  if (storage::isServerUrl(database)) {
    return false;
  }
  const QString out = QFileInfo(output).absoluteFilePath();
  const QString db = QFileInfo(database).absoluteFilePath();
  const QString canonical = QFileInfo(database).canonicalFilePath();
  for (const QString& suffix : {QString(), QString("-wal"), QString("-shm"), QString("-journal")}) {
    if (out == db + suffix ||
        (!canonical.isEmpty() && QFileInfo(output).canonicalFilePath() == canonical + suffix)) {
      return true;
    }
  }
  return false;
}

}  // namespace reachstim::cli
