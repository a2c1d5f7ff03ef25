#pragma once
// One GUI trial recorded into the database while it runs: the storage Recorder (its own thread) drains
// the TrialActivity's recorder rings (ArmSystem fills them beside the display ring), in batches, and the
// trial is closed with its movements and outcome when TrialController reports the end. What the database
// holds is what the trial's report files hold: the samples and events up to the tick after which the task
// had ended (TrialActivity::finishedTime_s); the arm held afterwards is not part of the trial.
//
// A failed write (disk full, file gone read-only) is reported by the recorder on its thread; it reaches the
// GUI as writeFailed() through a queued call (never from the tick thread, and the tick never waits for it).
// What was committed before stays in the file; the recorder keeps retrying the rest.
//
// Threading: GUI thread (construction, begin(), finish(), the destructor, signals); the accessors from any
// thread. begin() and finish() block the GUI thread until the recorder thread has stored the trial row /
// written the last batch (milliseconds).

#include "app/bedside/trial_activity.h"
#include "app/storage/recorder.h"

#include <QObject>
#include <QString>

#include <memory>

namespace reachstim::gui {

class TrialRecording : public QObject {
  Q_OBJECT
 public:
  // GUI thread. Keeps the activity (and so its rings) alive while the recorder drains them.
  TrialRecording(storage::StoreFactory store, std::shared_ptr<bedside::TrialActivity> activity,
                 QObject* parent = nullptr);
  // GUI thread. A trial still open is closed as interrupted (the recorder's destructor), then the
  // recorder thread is joined.
  ~TrialRecording() override;

  // GUI thread; not RT-safe. The trial row exists, marked running, when this returns an id.
  Result<std::int64_t> begin(const storage::TrialStart& start);
  // GUI thread; not RT-safe. Writes what is left, then `outsideEvents` (recorded beside the tick, the module
  // link's), and closes the trial.
  storage::Status finish(trials::TrialOutcome outcome, const std::vector<trials::MovementResult>& movements,
                         std::vector<Event> outsideEvents = {});

  // Any thread.
  bool recording() const { return recorder_->recording(); }
  std::int64_t trialId() const { return recorder_->trialId(); }
  bool failed() const { return recorder_->writeFailed(); }
  // Any thread. The database server is unreachable; the records wait in the recorder's memory meanwhile.
  bool waitingForServer() const { return recorder_->waitingForServer(); }
  std::uint64_t samplesWritten() const { return recorder_->samplesWritten(); }
  // Any thread. Records lost to a full recorder ring during this trial (shown, never silent).
  std::uint64_t samplesDropped() const { return recorder_->samplesDropped(); }
  std::uint64_t eventsDropped() const { return recorder_->eventsDropped(); }
  std::string lastError() const { return recorder_->lastError(); }

 signals:
  // GUI thread (queued from the recorder thread). The first failed write of this trial.
  void writeFailed(const QString& message);

 private:
  std::shared_ptr<bedside::TrialActivity> activity_;  // declared first: destroyed after the recorder
  std::unique_ptr<storage::Recorder> recorder_;
};

}  // namespace reachstim::gui
