#include "app/bedside/activity_loop.h"

namespace reachstim::bedside {

namespace {
// The fast runner waits once the GUI has this many records left to drain (well below every queue's
// capacity), so a faster-than-real-time run never drops a record.
constexpr std::size_t kBacklogLimit = 1024;
}  // namespace

bool ActivityLoop::submit(Activity* next) noexcept {
  // Only this thread fills next_ and empties retired_; the tick fills retired_ BEFORE it empties next_,
  // so an empty next_ seen here means any retirement of the last hand-over is visible too.
  if (next_.load(std::memory_order_acquire) != nullptr ||
      retired_.load(std::memory_order_acquire) != nullptr) {
    return false;
  }
  next_.store(next, std::memory_order_release);
  return true;
}

TickContext ActivityLoop::localContext(const TickContext& context) const noexcept {
  TickContext local;
  local.index = context.index - start_.index;
  if (virtualClock_) {
    local.scheduled_s = static_cast<double>(local.index) * kSamplePeriod;
    local.now_s = local.scheduled_s;
  } else {
    local.scheduled_s = context.scheduled_s - start_.scheduled_s;
    local.now_s = context.now_s - start_.scheduled_s;
  }
  local.overrun = context.overrun;
  return local;
}

void ActivityLoop::tick(const TickContext& context) noexcept {
  if (Activity* next = next_.load(std::memory_order_acquire)) {
    if (current_ != nullptr) {
      retired_.store(current_, std::memory_order_release);
    }
    current_ = next;
    start_ = context;
    fastForward_.store(next->fastForward(), std::memory_order_release);
    next_.store(nullptr, std::memory_order_release);
  }
  ticks_.fetch_add(1, std::memory_order_acq_rel);
  if (current_ == nullptr) {
    return;  // nothing submitted yet: the devices keep their safe power-up state
  }
  const TickContext local = localContext(context);
  if (drill_) {
    drill_->apply(context.now_s);  // so the tick a fault is due in already reads the broken devices
  }
  current_->tick(local);
  if (clock_) {
    clock_->advance(kSamplePeriod);
  }
  current_->afterAdvance(local);
}

bool ActivityLoop::backlogged() const noexcept {
  return current_ != nullptr && current_->backlog() >= kBacklogLimit;
}

}  // namespace reachstim::bedside
