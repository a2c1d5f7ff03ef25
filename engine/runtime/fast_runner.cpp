#include "engine/runtime/fast_runner.h"

#include "engine/common/arm.h"

#include <chrono>
#include <thread>

namespace reachstim {

void FastRunner::start(PacedTickHandler& loop) {
  if (thread_.joinable()) {
    return;
  }
  stop_.store(false, std::memory_order_release);
  thread_ = std::thread([this, &loop] { run(&loop); });
}

void FastRunner::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) {
    thread_.join();
  }
}

void FastRunner::run(PacedTickHandler* loop) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration<double>(kSamplePeriod);
  auto due = Clock::now();
  for (std::uint64_t index = 0; !stop_.load(std::memory_order_acquire); ++index) {
    TickContext context;
    context.index = index;
    context.scheduled_s = static_cast<double>(index) * kSamplePeriod;
    context.now_s = context.scheduled_s;
    loop->tick(context);

    while (loop->backlogged() && !stop_.load(std::memory_order_acquire)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the GUI catches up
    }
    const double factor = loop->fastForward() ? factor_ : 1.0;
    if (factor <= 0.0) {
      due = Clock::now();
      continue;
    }
    due += std::chrono::duration_cast<Clock::duration>(period / factor);
    const auto now = Clock::now();
    if (due < now - std::chrono::milliseconds(200)) {
      due = now;  // fell far behind (a slow machine): carry on from here instead of bursting
    }
    std::this_thread::sleep_until(due);
  }
}

}  // namespace reachstim
