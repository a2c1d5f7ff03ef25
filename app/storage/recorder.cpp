#include "app/storage/recorder.h"

#include <pthread.h>

#include <algorithm>
#include <optional>

namespace reachstim::storage {

namespace {

constexpr std::size_t kDrainChunk = 1024;  // records copied out of a queue per popBatch call

}  // namespace

StoreFactory storeAt(const QString& location, const OpenOptions& options) {
  return [location, options]() -> Result<std::unique_ptr<TrialStore>> {
    auto store = SqlTrialStore::open(location, options);
    if (!store) {
      return Error{store.error()};
    }
    return std::unique_ptr<TrialStore>(std::move(store.value()));
  };
}

Recorder::Recorder(StoreFactory store, std::unique_ptr<RecordSource<TelemetryRecord>> telemetry,
                   std::unique_ptr<RecordSource<Event>> events, RecorderOptions options)
    : factory_(std::move(store)),
      telemetry_(std::move(telemetry)),
      events_(std::move(events)),
      options_(options) {
  scratchSamples_.resize(kDrainChunk);
  scratchEvents_.resize(kDrainChunk);
}

Recorder::~Recorder() {
  if (thread_.joinable()) {
    finishTrial(trials::TrialOutcome::Interrupted, {});
  }
}

void Recorder::onWriteFailure(std::function<void(const std::string&)> callback) {
  onFailure_ = std::move(callback);
}

Result<std::int64_t> Recorder::beginTrial(const TrialStart& start) {
  if (thread_.joinable()) {
    return Error{"the recorder is already recording trial " + std::to_string(trialId())};
  }
  finishRequested_ = false;
  finished_ = std::promise<Status>();
  failureReported_ = false;
  writeFailed_.store(false);
  waitingForServer_.store(false);
  samplesWritten_.store(0);
  eventsWritten_.store(0);
  samplesDroppedAtBegin_.store(telemetry_->dropped());
  eventsDroppedAtBegin_.store(events_->dropped());
  {
    std::lock_guard lock(mutex_);
    lastError_.clear();
  }
  std::promise<Result<std::int64_t>> begun;
  auto result = begun.get_future();
  thread_ = std::thread(&Recorder::run, this, start, std::move(begun));
  auto id = result.get();
  if (!id) {
    thread_.join();
  }
  return id;
}

Status Recorder::finishTrial(trials::TrialOutcome outcome,
                             const std::vector<trials::MovementResult>& movements,
                             std::vector<Event> outsideEvents) {
  if (!thread_.joinable()) {
    return Error{"the recorder has no trial open"};
  }
  auto finished = finished_.get_future();
  {
    std::lock_guard lock(mutex_);
    finishRequested_ = true;
    end_ = TrialEnd{};
    end_.outcome = outcome;
    end_.movements = movements;
    outsideEvents_ = std::move(outsideEvents);
  }
  wake_.notify_one();
  Status status = finished.get();
  thread_.join();
  return status;
}

std::uint64_t Recorder::samplesDropped() const {
  return telemetry_->dropped() - samplesDroppedAtBegin_.load();
}

std::uint64_t Recorder::eventsDropped() const {
  return events_->dropped() - eventsDroppedAtBegin_.load();
}

std::string Recorder::lastError() const {
  std::lock_guard lock(mutex_);
  return lastError_;
}

void Recorder::run(TrialStart start, std::promise<Result<std::int64_t>> begun) {
  pthread_setname_np(pthread_self(), "recorder");
  auto opened = factory_();
  if (!opened) {
    begun.set_value(Error{opened.error()});
    return;
  }
  std::unique_ptr<TrialStore> store = std::move(opened.value());
  auto id = store->beginTrial(start);
  if (!id) {
    begun.set_value(Error{id.error()});
    return;
  }
  trialId_.store(*id, std::memory_order_release);
  recording_.store(true, std::memory_order_release);
  begun.set_value(*id);

  auto lastDurable = std::chrono::steady_clock::now();
  std::optional<std::chrono::steady_clock::time_point> finishAt;  // when the finish was first seen
  bool more = false;  // the last drain stopped at the backlog bound: go on without waiting
  while (true) {
    bool finishing = false;
    if (finishAt) {
      std::this_thread::sleep_for(options_.batch_period);  // waiting for the server to come back
      finishing = true;
    } else {
      std::unique_lock lock(mutex_);
      if (!more) {
        wake_.wait_for(lock, options_.batch_period, [this] { return finishRequested_; });
      }
      finishing = finishRequested_;
    }
    more = drain();
    if (finishing && !more) {
      // The queue is empty for good: the events recorded beside the tick go after its last ones.
      std::lock_guard lock(mutex_);
      pendingEvents_.insert(pendingEvents_.end(), outsideEvents_.begin(), outsideEvents_.end());
      outsideEvents_.clear();
    }
    writePending(*store);
    if (!pendingSamples_.empty() || !pendingEvents_.empty()) {
      more = false;  // the write failed: retry after a period instead of spinning
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - lastDurable >= options_.durable_period) {
      store->makeDurable();  // a busy reader can delay it; the next second tries again
      lastDurable = now;
    }
    if (finishing && !more) {
      const bool unwritten = !pendingSamples_.empty() || !pendingEvents_.empty();
      if (!finishAt) {
        finishAt = now;
      }
      if (unwritten && waitingForServer() && now - *finishAt < options_.finish_retry) {
        continue;
      }
      break;
    }
  }

  Status status = Done{};
  if (!pendingSamples_.empty() || !pendingEvents_.empty()) {
    status = Error{"the last " + std::to_string(pendingSamples_.size()) + " samples and " +
                   std::to_string(pendingEvents_.size()) + " events could not be written: " + lastError()};
  } else if (auto closed = store->finishTrial(*id, trialEnd()); !closed) {
    reportFailure(closed.error());
    status = closed;
  } else {
    store->makeDurable();
  }
  pendingSamples_.clear();
  pendingEvents_.clear();
  recording_.store(false, std::memory_order_release);
  store.reset();  // the connection closes on the thread that opened it
  finished_.set_value(status);
}

bool Recorder::drain() {
  // Never more than max_backlog records in memory: beyond that they wait in the queue, and what the
  // queue cannot take is refused and counted there (SpscQueue::dropped), so no loss goes uncounted.
  const auto take = [](auto& source, auto& scratch, auto& pending, std::size_t cap) {
    while (pending.size() < cap) {
      const std::size_t room = std::min(scratch.size(), cap - pending.size());
      const std::size_t n = source.popBatch(scratch.data(), room);
      if (n == 0) {
        return false;
      }
      pending.insert(pending.end(), scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(n));
    }
    return true;
  };
  const bool moreSamples = take(*telemetry_, scratchSamples_, pendingSamples_, options_.max_backlog);
  const bool moreEvents = take(*events_, scratchEvents_, pendingEvents_, options_.max_backlog);
  return moreSamples || moreEvents;
}

void Recorder::writePending(TrialStore& store) {
  if (pendingSamples_.empty() && pendingEvents_.empty()) {
    return;
  }
  auto written = store.appendTelemetry(trialId(), pendingSamples_, pendingEvents_);
  if (!written) {
    const bool roomLeft =
        pendingSamples_.size() < options_.max_backlog && pendingEvents_.size() < options_.max_backlog;
    if (store.connectionLost() && roomLeft) {
      // Not a failure yet: the trial goes on and the records wait here until the server is back.
      std::lock_guard lock(mutex_);
      lastError_ = "the server is unreachable; " + std::to_string(pendingSamples_.size()) + " samples and " +
                   std::to_string(pendingEvents_.size()) + " events wait in memory: " + written.error();
      waitingForServer_.store(true, std::memory_order_release);
      return;
    }
    reportFailure(written.error());
    return;  // kept for the next batch
  }
  if (waitingForServer_.exchange(false) && !writeFailed()) {
    std::lock_guard lock(mutex_);
    lastError_.clear();  // everything that waited is written now
  }
  samplesWritten_.fetch_add(pendingSamples_.size(), std::memory_order_relaxed);
  eventsWritten_.fetch_add(pendingEvents_.size(), std::memory_order_relaxed);
  pendingSamples_.clear();
  pendingEvents_.clear();
}

void Recorder::reportFailure(const std::string& message) {
  {
    std::lock_guard lock(mutex_);
    lastError_ = message;
  }
  writeFailed_.store(true, std::memory_order_release);
  if (!failureReported_) {
    failureReported_ = true;
    if (onFailure_) {
      onFailure_(message);
    }
  }
}

TrialEnd Recorder::trialEnd() {
  std::lock_guard lock(mutex_);
  TrialEnd end = end_;
  end.samples_dropped = samplesDropped();
  end.events_dropped = eventsDropped();
  end.ended_at = QDateTime::currentDateTimeUtc();
  return end;
}

}  // namespace reachstim::storage
