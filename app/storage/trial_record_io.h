#pragma once
// A whole TrialRecord into and out of a TrialStore: what `reachstim-cli trial --db` does after a
// headless run, what tests use, and the inverse the export uses. (Recording while the trial runs goes
// through the Recorder instead.)

#include "app/storage/trial_store.h"

namespace reachstim::storage {

// Owning thread of the store; not RT-safe. Stores samples, events, movements and the outcome, with
// subject, trial number and task taken from the record (`start` supplies the session and the time).
// Returns the new trial id.
Result<std::int64_t> saveTrialRecord(TrialStore& store, const trials::TrialRecord& record,
                                     TrialStart start = {});

// Owning thread of the store; not RT-safe. Same as store.loadTrial(id).
Result<trials::TrialRecord> loadTrialRecord(TrialStore& store, std::int64_t trialId);

}  // namespace reachstim::storage
