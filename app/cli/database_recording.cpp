#include "app/cli/database_recording.h"

#include "app/storage/store_location.h"

namespace reachstim::cli {

Result<bool> DatabaseRecording::started(bedside::ArmSystem& system, const trials::TrialRecord& header) {
  recorder_ = std::make_unique<storage::Recorder>(storage::storeAt(path_), system.recordTelemetry(),
                                                  system.recordEvents());
  recorder_->onWriteFailure([&system](const std::string&) { system.post(bedside::TaskCommand::Abort); });
  storage::TrialStart start;
  start.session_id = sessionId_;
  start.subject = QString::fromStdString(header.subject);
  start.trial_number = header.trial;
  start.task = QString::fromStdString(header.task);
  auto id = recorder_->beginTrial(start);
  if (!id) {
    recorder_.reset();
    return Error{"database '" + storage::displayLocation(path_).toStdString() + "': " + id.error()};
  }
  lastTrialId_ = *id;
  return true;
}

Result<bool> DatabaseRecording::finished(const trials::TrialRecord& record) {
  if (!recorder_) {
    return Error{"no recording was started"};
  }
  const auto status = recorder_->finishTrial(record.outcome, record.movements);
  const std::string lastError = recorder_->lastError();
  recorder_.reset();
  if (!status) {
    return Error{"database '" + storage::displayLocation(path_).toStdString() + "': " + status.error()};
  }
  if (!lastError.empty()) {
    return Error{"database '" + storage::displayLocation(path_).toStdString() + "': " + lastError};
  }
  return true;
}

}  // namespace reachstim::cli
