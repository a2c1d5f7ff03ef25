#pragma once
// A ReachStim database opened for reading only, for the commands that must never change it (report,
// progress): the same open and refusals as everywhere (storage::SqlTrialStore: damaged, truncated,
// foreign or newer files are refused and left byte-identical), plus an old schema, which could only be
// read after an upgrade that writes the file.

#include "app/storage/sql_trial_store.h"

#include <memory>

namespace reachstim::cli {

// Not RT-safe; the calling thread owns the store. The error is one line naming the file.
Result<std::unique_ptr<storage::SqlTrialStore>> openDatabaseForReading(const QString& path);

// True when `output` names the database file or one of its -wal/-shm/-journal companions.
bool isDatabaseFile(const QString& output, const QString& database);

}  // namespace reachstim::cli
