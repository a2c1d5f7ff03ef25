#include "app/bedside/activity.h"

namespace reachstim::bedside {

namespace {
std::atomic<std::uint32_t> nextId{1};
}  // namespace

Command makeCommand(SetupCommand kind, int argument, const JointArray& values) {
  Command c;
  c.kind = static_cast<std::uint16_t>(kind);
  c.argument = argument;
  c.values = values;
  return c;
}

Activity::Activity(ActivityKind kind) : kind_(kind), id_(nextId.fetch_add(1, std::memory_order_relaxed)) {}

void Activity::tick(const TickContext& local) noexcept {
  ticks_.fetch_add(1, std::memory_order_seq_cst);
  // Pairs with the fence after EmergencyStop::raise() in BedsideController: either this tick sees the
  // stop, or the GUI saw this tick's count and knows the stop may land one tick later.
  std::atomic_thread_fence(std::memory_order_seq_cst);
  run(local);
}

void Activity::publish(ActivityStatus& status) noexcept {
  status.activity = id_;
  status.kind = kind_;
  status.ticks = ticks_.load(std::memory_order_relaxed);
  status_.publish(status);
}

}  // namespace reachstim::bedside
