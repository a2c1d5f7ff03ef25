#include "app/gui/trial_recording.h"

#include <QMetaObject>

namespace reachstim::gui {

namespace {

// A recorder ring read up to the trial's end: records stamped after TrialActivity::finishedTime_s are
// popped and dropped (the activity goes on holding the arm, and the ring goes on filling, after the task
// ended). Records leave the tick in time order, so the first late one ends the batch. Recorder thread.
template <typename T, std::size_t Capacity>
class UntilTrialEnd final : public storage::RecordSource<T> {
 public:
  UntilTrialEnd(SpscQueue<T, Capacity>& queue, const bedside::TrialActivity& activity)
      : queue_(queue), activity_(activity) {}

  std::size_t popBatch(T* out, std::size_t max) noexcept override {
    const std::size_t n = queue_.popBatch(out, max);
    // Read after the pop: a record pushed after the end tick comes with that tick's finishedTime_s.
    const double end_s = activity_.finishedTime_s();
    if (end_s < 0.0) {
      return n;
    }
    std::size_t kept = 0;
    while (kept < n && out[kept].time_s <= end_s + 1e-9) {
      ++kept;
    }
    return kept;
  }
  std::uint64_t dropped() const noexcept override { return queue_.dropped(); }

 private:
  SpscQueue<T, Capacity>& queue_;
  const bedside::TrialActivity& activity_;
};

}  // namespace

TrialRecording::TrialRecording(storage::StoreFactory store, std::shared_ptr<bedside::TrialActivity> activity,
                               QObject* parent)
    : QObject(parent), activity_(std::move(activity)) {
  auto samples = std::make_unique<UntilTrialEnd<TelemetryRecord, bedside::ArmSystem::kRecordCapacity>>(
      activity_->recordTelemetry(), *activity_);
  auto events = std::make_unique<UntilTrialEnd<Event, bedside::ArmSystem::kEventCapacity>>(
      activity_->recordEvents(), *activity_);
  recorder_ = std::make_unique<storage::Recorder>(std::move(store), std::move(samples), std::move(events));
  // Recorder thread: never blocks; the signal is emitted on the GUI thread. The recorder is joined in the
  // destructor, before this object goes, so the call always finds it.
  recorder_->onWriteFailure([this](const std::string& message) {
    activity_->detachRecorder();  // the fast runner must not wait for a ring the disk cannot take
    QMetaObject::invokeMethod(
        this, [this, text = QString::fromStdString(message)] { emit writeFailed(text); },
        Qt::QueuedConnection);
  });
}

TrialRecording::~TrialRecording() {
  recorder_.reset();  // closes an open trial as interrupted and joins, while the activity still exists
}

Result<std::int64_t> TrialRecording::begin(const storage::TrialStart& start) {
  auto id = recorder_->beginTrial(start);
  if (!id) {
    activity_->detachRecorder();
  }
  return id;
}

storage::Status TrialRecording::finish(trials::TrialOutcome outcome,
                                       const std::vector<trials::MovementResult>& movements,
                                       std::vector<Event> outsideEvents) {
  auto status = recorder_->finishTrial(outcome, movements, std::move(outsideEvents));
  activity_->detachRecorder();
  return status;
}

}  // namespace reachstim::gui
