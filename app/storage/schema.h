#pragma once
// The database schema as an ordered list of migrations. A file records the versions applied to it in
// schema_migrations; opening a file applies the missing ones, each in its own transaction. A migration
// is never edited once released: a change is a new migration appended at the end.

#include "app/storage/storage_types.h"

#include <QSqlDatabase>

namespace reachstim::storage {

inline constexpr int kLatestSchemaVersion = 2;

// Owning thread of `db`; not RT-safe. 0 for an empty file, -1 when the file has tables but no
// schema_migrations (not a ReachStim database), otherwise the highest applied version.
Result<int> schemaVersionOf(QSqlDatabase& db);

// Owning thread of `db`; not RT-safe. Applies the migrations after `current` up to `target` (tests pass
// an older target to build old-version files). Returns the version reached.
Result<int> migrate(QSqlDatabase& db, int current, int target = kLatestSchemaVersion);

}  // namespace reachstim::storage
