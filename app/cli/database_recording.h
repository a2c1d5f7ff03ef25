#pragma once
// `reachstim-cli trial --db FILE`: each trial is recorded into the database while it runs, through the
// same Recorder and queues the application uses. A failed write aborts the task at once (headless, nobody
// is there to decide otherwise); what was recorded stays in the file.

#include "app/bedside/headless_trial.h"
#include "app/storage/recorder.h"

#include <QString>

#include <memory>

namespace reachstim::cli {

class DatabaseRecording final : public bedside::TrialObserver {
 public:
  // sessionId 0: the trials belong to no stored session.
  explicit DatabaseRecording(QString path, std::int64_t sessionId = 0)
      : path_(std::move(path)), sessionId_(sessionId) {}

  Result<bool> started(bedside::ArmSystem& system, const trials::TrialRecord& header) override;
  Result<bool> finished(const trials::TrialRecord& record) override;

  std::int64_t lastTrialId() const { return lastTrialId_; }

 private:
  QString path_;
  std::int64_t sessionId_ = 0;
  std::unique_ptr<storage::Recorder> recorder_;
  std::int64_t lastTrialId_ = 0;
};

}  // namespace reachstim::cli
