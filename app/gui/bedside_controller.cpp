#include "app/gui/bedside_controller.h"

#include "app/bedside/supervised_activity.h"

#include <QTimer>

#include <algorithm>
#include <atomic>

namespace reachstim::gui {

namespace {
constexpr std::size_t kBatch = 256;
}  // namespace

BedsideController::BedsideController(bedside::Backends backends, const BedsideOptions& options,
                                     QObject* parent)
    : QObject(parent), options_(options), backends_(std::move(backends)) {
  if (!backends_.complete()) {
    error_ = tr("No stimulator, exoskeleton and tracker to work with (%1).")
                 .arg(QString::fromStdString(backends_.description));
    return;
  }
  if (options.mode == settings::RunMode::Fast && backends_.clock == nullptr) {
    error_ = tr("The fast mode runs a simulated world faster than real time; %1 has none.")
                 .arg(QString::fromStdString(backends_.description));
    return;
  }
  if (backends_.faults) {
    drill_ = std::make_unique<bedside::LiveFaultDrill>(*backends_.faults, emergencyStop_);
  }
  loop_ = std::make_unique<bedside::ActivityLoop>(backends_.clock, options.mode == settings::RunMode::Fast,
                                                  drill_.get());
  timer_ = new QTimer(this);
  timer_->setInterval(kDrainIntervalMs);
  connect(timer_, &QTimer::timeout, this, &BedsideController::drain);
  timer_->start();
}

BedsideController::~BedsideController() {
  if (realtime_) {
    realtime_->stop();
  }
  if (fast_) {
    fast_->stop();
  }
}

bool BedsideController::running() const {
  return (realtime_ && realtime_->running()) || (fast_ && fast_->running());
}

void BedsideController::startRunner() {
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

void BedsideController::start(std::shared_ptr<bedside::Activity> activity) {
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

std::uint64_t BedsideController::emergencyStop(EStopSource source) {
  emergencyStop_.raise(source);
  // Pairs with the fence in Activity::tick(): a tick whose count is not in the value read below sees the
  // stop.
  std::atomic_thread_fence(std::memory_order_seq_cst);
  const std::uint64_t started = current_ ? current_->ticksStarted() : 0;
  emit emergencyStopRequested(source);
  return started;
}

void BedsideController::therapistReset() {
  if (!current_ && loop_) {
    // Nothing runs yet: a holding activity carries the reset (only the tick may clear the stop).
    start(std::make_shared<bedside::HoldActivity>(backends_, emergencyStop_, SafetyLimits{}));
  }
  if (current_) {
    current_->requestReset();
  }
}

Result<FaultSpec> BedsideController::armFault(const QString& text) {
  if (!drill_) {
    return Error{tr("Fault drills are for the virtual patient; %1 cannot break on request.")
                     .arg(QString::fromStdString(backends_.description))
                     .toStdString()};
  }
  auto fault = bedside::parseFaultSpec(text.toStdString());
  if (!fault) {
    return fault;
  }
  if (!drill_->arm(*fault)) {
    return Error{tr("Too many faults waiting to be armed; try again.").toStdString()};
  }
  return fault;
}

void BedsideController::repairFaults() {
  if (drill_) {
    drill_->requestRepair();
  }
}

void BedsideController::drainInto(bedside::Activity& activity, bool emitSignals) {
  bedside::ActivityLog& log = activity.log();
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

bool BedsideController::beginSessionDay(const QDate& date, int earlierSessions) {
  if (!backends_.session_day) {
    return false;
  }
  backends_.session_day->beginSessionDay(date.toJulianDay(), earlierSessions);
  return true;
}

void BedsideController::drain() {
  if (!loop_) {
    return;
  }
  if (bedside::Activity* retired = loop_->collectRetired()) {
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
  if (drill_ && drill_->injectedCount() != drillReported_) {
    FaultSpec last;
    drill_->takeInjected(&last);
    const auto count = static_cast<int>(drill_->injectedCount() - drillReported_);
    drillReported_ = drill_->injectedCount();
    emit faultInjected(QString::fromStdString(bedside::faultText(last)), count);
  }
  emit drained();
}

}  // namespace reachstim::gui
