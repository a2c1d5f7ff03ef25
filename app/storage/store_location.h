#pragma once
// Where a store lives: a path is a SQLite file, `postgresql://USER[:PASSWORD]@HOST[:PORT]/DBNAME` a
// PostgreSQL server (Qt's QPSQL driver). Every command, the GUI setting storage/database and the recorder
// take one such text; SqlTrialStore::open makes the choice.

#include "app/storage/storage_types.h"

#include <QString>

namespace reachstim::storage {

struct ServerAddress {
  QString user;
  QString password;  // may be empty: libpq then asks ~/.pgpass or PGPASSWORD
  QString host;
  int port = 5432;
  QString database;
};

// Any thread; not RT-safe. True when `location` starts with postgresql:// (or postgres://).
bool isServerUrl(const QString& location);

// Any thread; not RT-safe. Percent-encoded characters in user and password are decoded. An error says
// which part is missing or wrong and never repeats the password.
Result<ServerAddress> parseServerUrl(const QString& url);

// Any thread; not RT-safe. The location as messages show it: a URL without its password, a path as given.
QString displayLocation(const QString& location);
// Any thread; not RT-safe. The location as JSON output names it: a URL without its password, a path
// made absolute.
QString absoluteLocation(const QString& location);

// Any thread; not RT-safe. For commands that read an existing database and must not create one: a file
// must exist; a server is asked when it is opened.
bool mayExist(const QString& location);
// Any thread; not RT-safe. Whether to open read-write (so an old schema can be upgraded): a file that
// checkWritable() accepts, or a server (which refuses what the role may not do).
bool mayWrite(const QString& location);

}  // namespace reachstim::storage
