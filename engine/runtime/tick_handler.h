#pragma once
// The one thing the runners call: a tick function over a TickContext. The same handler runs at
// 25 Hz on the real-time thread (RealtimeRunner) and as fast as possible on a virtual clock
// (VirtualClockRunner), so controllers are tested exactly as they run (ARCHITECTURE.md "One tick").

#include <cstdint>

namespace reachstim {

struct TickContext {
  std::uint64_t index = 0;   // 0, 1, 2, ... consecutive, also across skipped periods
  double now_s = 0.0;        // when this tick actually started, s since tick 0 was due
  double scheduled_s = 0.0;  // when it was due (a whole number of periods since the start)
  bool overrun = false;      // the previous tick missed its deadline (and periods were skipped)
};

class TickHandler {
 public:
  virtual ~TickHandler() = default;
  // Runner's thread only; must be real-time safe: no allocation, no blocking, no exceptions.
  virtual void tick(const TickContext& context) noexcept = 0;
};

}  // namespace reachstim
