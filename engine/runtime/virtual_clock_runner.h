#pragma once
// VirtualClockRunner: calls the same TickHandler as RealtimeRunner, as fast as possible, on a
// virtual time base (now_s = scheduled_s = index * period). For tests, batch simulation and
// headless trials: the tick cannot tell the difference, so what is tested is what runs
// (ARCHITECTURE.md "One tick", step 2; STYLE.md item 8).

#include "engine/common/arm.h"
#include "engine/common/result.h"
#include "engine/runtime/tick_handler.h"

#include <cstdint>
#include <limits>

namespace reachstim {

class VirtualClockRunner {
 public:
  // Any thread; real-time safe. 40 ms per tick.
  VirtualClockRunner() = default;
  // Any thread; not real-time safe. Error unless the period is a positive finite number.
  static Result<VirtualClockRunner> create(double period_s);

  // Calling thread; real-time safe if the handler is. Runs `ticks` ticks, continuing the virtual
  // clock from the previous call. Returns the number of ticks run (= ticks).
  std::uint64_t run(TickHandler& handler, std::uint64_t ticks) noexcept;

  // Calling thread; real-time safe if the handler and predicate are. Ticks until done(context) --
  // asked after each tick -- returns true, or maxTicks ticks have run. Returns the ticks run.
  template <typename Predicate>
  std::uint64_t runUntil(TickHandler& handler, Predicate&& done,
                         std::uint64_t maxTicks = std::numeric_limits<std::uint64_t>::max()) {
    std::uint64_t n = 0;
    while (n < maxTicks) {
      const TickContext context = next();
      handler.tick(context);
      ++n;
      if (done(static_cast<const TickContext&>(context))) {
        break;
      }
    }
    return n;
  }

  // Calling thread; real-time safe. The next tick reports overrun = true (to exercise overrun
  // handling without a slow machine).
  void markNextTickOverrun() noexcept { overrunNext_ = true; }
  // Calling thread; real-time safe. Ticks run so far (= the next tick's index).
  std::uint64_t ticks() const noexcept { return index_; }
  // Calling thread; real-time safe. Virtual time of the next tick, s.
  double now_s() const noexcept { return static_cast<double>(index_) * period_s_; }
  // Calling thread; real-time safe.
  double period_s() const noexcept { return period_s_; }
  // Calling thread; real-time safe. Back to tick 0 at time 0.
  void reset() noexcept {
    index_ = 0;
    overrunNext_ = false;
  }

 private:
  explicit VirtualClockRunner(double period_s) : period_s_(period_s) {}
  TickContext next() noexcept;

  double period_s_ = kSamplePeriod;
  std::uint64_t index_ = 0;
  bool overrunNext_ = false;
};

}  // namespace reachstim
