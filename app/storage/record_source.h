#pragma once
// What the recorder drains: the consumer side of a telemetry or event queue. QueueSource adapts any
// SpscQueue, whatever its capacity, so the recorder works on ArmSystem's queues as they are.

#include "engine/runtime/spsc_queue.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <thread>

namespace reachstim::storage {

template <typename T>
class RecordSource {
 public:
  virtual ~RecordSource() = default;
  // Consumer thread only (the recorder thread); real-time safe. Up to max oldest records.
  virtual std::size_t popBatch(T* out, std::size_t max) noexcept = 0;
  // Any thread; real-time safe. Records the producer could not push because the queue was full.
  virtual std::uint64_t dropped() const noexcept = 0;
};

template <typename T, std::size_t Capacity>
class QueueSource final : public RecordSource<T> {
 public:
  explicit QueueSource(SpscQueue<T, Capacity>& queue) : queue_(queue) {}
  // Consumer thread only; real-time safe.
  std::size_t popBatch(T* out, std::size_t max) noexcept override { return queue_.popBatch(out, max); }
  // Any thread; real-time safe.
  std::uint64_t dropped() const noexcept override { return queue_.dropped(); }

 private:
  SpscQueue<T, Capacity>& queue_;
};

// Producer thread of a queue that is NOT the real-time tick (a virtual-clock trial driver that forwards
// what it drains into the recorder's queue); not RT-safe: it waits while the queue is full instead of
// dropping, so nothing is counted as lost. The producer's view of the size never undercounts, so the
// push after the wait always succeeds.
template <typename T, std::size_t Capacity>
void pushWaiting(SpscQueue<T, Capacity>& queue, const T& value) {
  while (queue.sizeApprox() >= Capacity) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  queue.tryPush(value);
}

}  // namespace reachstim::storage
