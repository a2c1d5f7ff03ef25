#pragma once
// The recorder: a thread that drains the tick's telemetry and event queues into the database, in
// batches, one transaction per batch every 200 ms (so at least once a second), and makes the file durable
// once a second. The tick never waits for it: the producer only pushes into its SPSC queue, and a push
// into a full queue is counted by the queue (SpscQueue::dropped) and reported here, never silent.
//
// Life of one trial (RAII, like LabRecorder's recording object):
//   Recorder recorder(storeAt(path), system.telemetry(), system.events());
//   auto id = recorder.beginTrial(start);     // the trial row exists, marked running
//   ... the runner ticks; the recorder drains ...
//   auto done = recorder.finishTrial(outcome, movements);  // the rest drained, trial closed
// A Recorder destroyed with its trial open closes it as "interrupted"; a process killed meanwhile
// leaves it running, and the next open of the database marks it interrupted, keeping every sample.
//
// A failed write (disk full, file gone read-only) sets writeFailed(), keeps the unwritten records in
// memory (up to RecorderOptions::max_backlog; beyond that they stay in the queue, which counts what it
// must refuse), retries every batch, and calls the failure callback once, so the application can stop
// stimulation safely. A server that went away is different: the trial goes on, the records wait in that
// same backlog while the store reconnects at every batch, waitingForServer() and lastError() say so, and
// only a backlog that is full (nothing more can be kept) counts as a failed write. finishTrial() waits up
// to RecorderOptions::finish_retry for the server before it says what could not be written.
//
// Threads: construct, beginTrial(), finishTrial() and the destructor on one control thread (never the
// tick); the accessors from any thread. The queues' consumer side belongs to the recorder thread
// between beginTrial() and finishTrial(). The process needs a QCoreApplication (Qt loads QSQLITE).

#include "app/storage/record_source.h"
#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_store.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace reachstim::storage {

// Opens the store on the recorder thread (Qt SQL connections belong to the thread that made them).
using StoreFactory = std::function<Result<std::unique_ptr<TrialStore>>()>;

// Any thread; not RT-safe. A factory that opens `path` with SqlTrialStore::open.
StoreFactory storeAt(const QString& location, const OpenOptions& options = {});

struct RecorderOptions {
  std::chrono::milliseconds batch_period{200};     // one transaction per batch
  std::chrono::milliseconds durable_period{1000};  // TrialStore::makeDurable()
  std::size_t max_backlog = 25 * 600;              // records held in memory (one batch at most, or the
                                                   // backlog while writes fail): 10 min at 25 Hz
  std::chrono::milliseconds finish_retry{10000};   // finishTrial() waits this long for a lost server
};

class Recorder {
 public:
  // Control thread; not RT-safe. Nothing starts before beginTrial().
  template <std::size_t N, std::size_t M>
  Recorder(StoreFactory store, SpscQueue<TelemetryRecord, N>& telemetry, SpscQueue<Event, M>& events,
           RecorderOptions options = {})
      : Recorder(std::move(store), std::make_unique<QueueSource<TelemetryRecord, N>>(telemetry),
                 std::make_unique<QueueSource<Event, M>>(events), options) {}
  // Control thread; not RT-safe.
  Recorder(StoreFactory store, std::unique_ptr<RecordSource<TelemetryRecord>> telemetry,
           std::unique_ptr<RecordSource<Event>> events, RecorderOptions options = {});
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  // Control thread; not RT-safe. Closes an open trial as interrupted, then joins the thread.
  ~Recorder();

  // Control thread, before beginTrial(); not RT-safe. Runs on the recorder thread, once per trial, at
  // the first failed write; it must not block.
  void onWriteFailure(std::function<void(const std::string& message)> callback);

  // Control thread; not RT-safe; blocks until the trial row is stored (milliseconds). Starts draining.
  Result<std::int64_t> beginTrial(const TrialStart& start);
  // Control thread, after the producer stopped pushing; not RT-safe; blocks until everything queued is
  // written and the trial closed. An error leaves the trial running in the file (read as interrupted).
  // `outsideEvents` were recorded beside the tick, never through its queue (the module link's, stamped on
  // the task clock): they are written after the queue's last ones, and read back in time order.
  Status finishTrial(trials::TrialOutcome outcome, const std::vector<trials::MovementResult>& movements,
                     std::vector<Event> outsideEvents = {});

  // Any thread; real-time safe.
  bool recording() const { return recording_.load(std::memory_order_acquire); }
  std::int64_t trialId() const { return trialId_.load(std::memory_order_acquire); }
  bool writeFailed() const { return writeFailed_.load(std::memory_order_acquire); }
  // Any thread; real-time safe. The server is unreachable; the records wait in memory meanwhile.
  bool waitingForServer() const { return waitingForServer_.load(std::memory_order_acquire); }
  std::uint64_t samplesWritten() const { return samplesWritten_.load(std::memory_order_relaxed); }
  std::uint64_t eventsWritten() const { return eventsWritten_.load(std::memory_order_relaxed); }
  // Any thread; real-time safe. Records lost during this trial: pushes the full queue refused.
  std::uint64_t samplesDropped() const;
  std::uint64_t eventsDropped() const;
  // Any thread; not RT-safe (copies under a mutex). Empty while no write failed and the server (if any)
  // is reachable.
  std::string lastError() const;

 private:
  void run(TrialStart start, std::promise<Result<std::int64_t>> begun);
  bool drain();
  void writePending(TrialStore& store);
  void reportFailure(const std::string& message);
  TrialEnd trialEnd();

  StoreFactory factory_;
  std::unique_ptr<RecordSource<TelemetryRecord>> telemetry_;
  std::unique_ptr<RecordSource<Event>> events_;
  RecorderOptions options_;
  std::function<void(const std::string&)> onFailure_;

  std::thread thread_;
  mutable std::mutex mutex_;  // guards the finish request and lastError_; never taken by the tick
  std::condition_variable wake_;
  bool finishRequested_ = false;
  TrialEnd end_;
  std::vector<Event> outsideEvents_;
  std::promise<Status> finished_;
  std::string lastError_;

  // Recorder thread only.
  std::vector<TelemetryRecord> pendingSamples_;
  std::vector<Event> pendingEvents_;
  std::vector<TelemetryRecord> scratchSamples_;
  std::vector<Event> scratchEvents_;
  bool failureReported_ = false;

  std::atomic<bool> recording_{false};
  std::atomic<std::int64_t> trialId_{0};
  std::atomic<bool> writeFailed_{false};
  std::atomic<bool> waitingForServer_{false};
  std::atomic<std::uint64_t> samplesWritten_{0};
  std::atomic<std::uint64_t> eventsWritten_{0};
  std::atomic<std::uint64_t> samplesDroppedAtBegin_{0};  // the queues count from their construction
  std::atomic<std::uint64_t> eventsDroppedAtBegin_{0};
};

}  // namespace reachstim::storage
