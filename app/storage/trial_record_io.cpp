#include "app/storage/trial_record_io.h"

namespace reachstim::storage {

Result<std::int64_t> saveTrialRecord(TrialStore& store, const trials::TrialRecord& record, TrialStart start) {
  start.subject = QString::fromStdString(record.subject);
  start.trial_number = record.trial;
  start.task = QString::fromStdString(record.task);
  auto id = store.beginTrial(start);
  if (!id) {
    return id;
  }
  if (auto appended = store.appendTelemetry(*id, record.samples, record.events); !appended) {
    return Error{appended.error()};
  }
  TrialEnd end;
  end.outcome = record.outcome;
  end.movements = record.movements;
  if (auto finished = store.finishTrial(*id, end); !finished) {
    return Error{finished.error()};
  }
  return id;
}

Result<trials::TrialRecord> loadTrialRecord(TrialStore& store, std::int64_t trialId) {
  return store.loadTrial(trialId);
}

}  // namespace reachstim::storage
