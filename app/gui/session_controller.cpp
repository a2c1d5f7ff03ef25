#include "app/gui/session_controller.h"

#include "app/gui/supervised_activity.h"

#include <QTimer>

#include <algorithm>
#include <atomic>

namespace reachstim::gui {

namespace {
constexpr std::size_t kBatch = 256;
}  // namespace

SessionController::SessionController(const SessionOptions& options, QObject* parent)
    : QObject(parent), options_(options) {
  auto subject = sim::subjectPreset(options.subject.toStdString());
  if (!subject) {
    error_ = tr("Unknown virtual patient '%1'.").arg(options.subject);
    return;
  }
  subject_ = *subject;
  subject_.seed = options.seed;
  auto created = sim::VirtualPatient::create(subject_);
  if (!created) {
    error_ = tr("The virtual patient could not be created: %1").arg(QString::fromStdString(created.error()));
    return;
  }
  patient_ = std::move(created.value());
  loop_ = std::make_unique<SessionLoop>(*patient_, options.mode == settings::RunMode::Fast);
  timer_ = new QTimer(this);
  timer_->setInterval(kDrainIntervalMs);
  connect(timer_, &QTimer::timeout, this, &SessionController::drain);
  timer_->start();
}

SessionController::~SessionController() {
  if (realtime_) {
    realtime_->stop();
  }
  if (fast_) {
    fast_->stop();
  }
}

bool SessionController::running() const {
  return (realtime_ && realtime_->running()) || (fast_ && fast_->running());
}

void SessionController::startRunner() {
  if (running() || !loop_) {
    return;
  }
  if (options_.mode == settings::RunMode::Fast) {
    fast_ = std::make_unique<FastRunner>(options_.fast_factor);
    fast_->start(*loop_);
    return;
  }
  realtime_ = std::make_unique<RealtimeRunner>();
  auto started = realtime_->start(*loop_);
  if (!started) {
    runnerWarning_ = tr("The 25 Hz loop did not start: %1").arg(QString::fromStdString(started.error()));
    return;
  }
  runnerWarning_ = QString::fromUtf8(realtime_->schedulingWarning()).trimmed();
}

void SessionController::start(std::shared_ptr<Activity> activity) {
  if (!loop_ || !activity) {
    return;
  }
  if (current_ && current_ != waiting_) {
    retiring_.push_back(std::move(current_));  // it runs or ran: the tick hands it back when it lets go
  }
  // Current at once, so clicks already go into its mailbox; it ticks once the hand-over slot is free
  // (a superseded activity that never got there is simply dropped).
  current_ = std::move(activity);
  waiting_ = loop_->submit(current_.get()) ? nullptr : current_;
  startRunner();
  emit activityStarted(current_->kind());
}

std::uint64_t SessionController::emergencyStop(EStopSource source) {
  emergencyStop_.raise(source);
  // Pairs with the fence in Activity::tick(): a tick whose count is not in the value read below sees the
  // stop.
  std::atomic_thread_fence(std::memory_order_seq_cst);
  const std::uint64_t started = current_ ? current_->ticksStarted() : 0;
  emit emergencyStopRequested(source);
  return started;
}

void SessionController::therapistReset() {
  if (!current_ && loop_) {
    // Nothing runs yet: a holding activity carries the reset (only the tick may clear the stop).
    start(std::make_shared<HoldActivity>(*patient_, emergencyStop_, SafetyLimits{}));
  }
  if (current_) {
    current_->requestReset();
  }
}

void SessionController::drainInto(Activity& activity, bool emitSignals) {
  ActivityLog& log = activity.log();
  const auto firstRecord = static_cast<int>(log.telemetry.size());
  TelemetryRecord records[kBatch];
  for (std::size_t n; (n = activity.drainTelemetry(records, kBatch)) > 0;) {
    log.telemetry.insert(log.telemetry.end(), records, records + n);
  }
  const auto firstEvent = static_cast<int>(log.events.size());
  Event events[64];
  for (std::size_t n; (n = activity.drainEvents(events, 64)) > 0;) {
    log.events.insert(log.events.end(), events, events + n);
  }
  const bool fresh = activity.takeStatus(&log.status);
  log.hasStatus = log.hasStatus || fresh;
  if (!emitSignals) {
    return;
  }
  if (static_cast<int>(log.telemetry.size()) > firstRecord) {
    emit telemetryAppended(firstRecord, static_cast<int>(log.telemetry.size()) - firstRecord);
  }
  if (static_cast<int>(log.events.size()) > firstEvent) {
    emit eventsAppended(firstEvent, static_cast<int>(log.events.size()) - firstEvent);
  }
  if (fresh) {
    emit statusChanged();
  }
}

void SessionController::drain() {
  if (!loop_) {
    return;
  }
  if (Activity* retired = loop_->collectRetired()) {
    // The tick will never touch it again: take what it left, then let it go (others may keep it).
    const auto it = std::find_if(retiring_.begin(), retiring_.end(),
                                 [retired](const auto& a) { return a.get() == retired; });
    if (it != retiring_.end()) {
      drainInto(**it, false);
      retiring_.erase(it);
    }
  }
  if (waiting_ && loop_->submit(waiting_.get())) {
    waiting_.reset();
  }
  for (const auto& old : retiring_) {
    drainInto(*old, false);
  }
  if (current_) {
    drainInto(*current_, true);
  }
  emit drained();
}

}  // namespace reachstim::gui
