#pragma once
// Where the task state machine sends its events (phase changes, answers, emergency stops). The caller
// provides the sink: the real-time runner adapts its fixed-capacity SPSC queue, tests and the
// headless trial use FixedEventBuffer.

#include "engine/common/telemetry.h"

#include <array>
#include <cstddef>

namespace reachstim::tasks {

class TaskEventSink {
 public:
  virtual ~TaskEventSink() = default;
  // Called by the machine on its owner thread; implementations must be real-time safe (no
  // allocation, no blocking) and drop rather than wait when full.
  virtual void push(const Event& event) = 0;
};

// A sink with a fixed capacity chosen at compile time; events beyond it are counted, not stored.
template <std::size_t Capacity>
class FixedEventBuffer final : public TaskEventSink {
 public:
  // Owner thread; real-time safe.
  void push(const Event& event) override {
    if (size_ < Capacity) {
      events_[size_++] = event;
    } else {
      ++dropped_;
    }
  }
  // Owner thread; real-time safe.
  std::size_t size() const { return size_; }
  // Owner thread; real-time safe. i < size().
  const Event& operator[](std::size_t i) const { return events_[i]; }
  // Owner thread; real-time safe.
  std::size_t dropped() const { return dropped_; }
  // Owner thread; real-time safe. Forgets stored events (after the consumer copied them).
  void clear() {
    size_ = 0;
    dropped_ = 0;
  }

 private:
  std::array<Event, Capacity> events_{};
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace reachstim::tasks
