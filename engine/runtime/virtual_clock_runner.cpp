#include "engine/runtime/virtual_clock_runner.h"

#include <cmath>

namespace reachstim {

Result<VirtualClockRunner> VirtualClockRunner::create(double period_s) {
  if (!(std::isfinite(period_s) && period_s > 0.0)) {
    return Error{"the tick period must be a positive number of seconds"};
  }
  return VirtualClockRunner(period_s);
}

TickContext VirtualClockRunner::next() noexcept {
  TickContext context;
  context.index = index_;
  // index * period rather than a running sum, so time does not accumulate rounding error.
  context.scheduled_s = static_cast<double>(index_) * period_s_;
  context.now_s = context.scheduled_s;
  context.overrun = overrunNext_;
  overrunNext_ = false;
  ++index_;
  return context;
}

std::uint64_t VirtualClockRunner::run(TickHandler& handler, std::uint64_t ticks) noexcept {
  for (std::uint64_t i = 0; i < ticks; ++i) {
    handler.tick(next());
  }
  return ticks;
}

}  // namespace reachstim
