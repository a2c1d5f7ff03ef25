#pragma once
// Checks on the database file made before SQLite touches it, so that a damaged or foreign file is
// refused and left byte-identical, and a read-only one gives a clear message instead of a late failure.

#include "app/storage/storage_types.h"

#include <QString>

namespace reachstim::storage {

// Any thread; not RT-safe. <GenericDataLocation>/ReachStim/reachstim.sqlite, i.e.
// ~/.local/share/ReachStim/reachstim.sqlite (the folder is created when missing). A database left in the
// old place, <AppDataLocation>/reachstim.sqlite, is moved there first (the GUI's default only).
QString defaultDatabasePath();

// Any thread; not RT-safe. Reads only the first 100 bytes and the sizes of the file and its -wal: the
// SQLite magic, a valid page size and, when no WAL is pending, a length that matches the header's page
// count. A missing or empty file passes (it becomes a new database).
Status checkDatabaseHeader(const QString& path);

// Any thread; not RT-safe. The file (when it exists) and its folder must be writable, judged by the mode
// bits as well as by access(): a file an administrator made read-only stays untouched even for root.
Status checkWritable(const QString& path);

// The files SQLite has open in this process, counted per canonical path. Opening another descriptor on
// such a file and closing it would drop SQLite's POSIX locks (sqlite.org/howtocorrupt.html 2.2), so the
// header check is made only while no connection of this process has the file open.
class OpenFiles {
 public:
  // Any thread; not RT-safe. Registers one more connection on `path`; runs the header check first
  // when it is the first one. On error nothing is registered.
  static Status acquire(const QString& path);
  // Any thread; not RT-safe. After the connection is closed.
  static void release(const QString& path);
};

}  // namespace reachstim::storage
