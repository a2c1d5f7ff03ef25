#pragma once
// A lock-free "latest value" box between exactly one writer thread and one reader thread (a triple
// buffer): the writer never waits and never allocates, the reader always gets the newest complete value
// and never a torn one. Used for the activity status the tick publishes every 40 ms, where only the
// newest snapshot matters (a queue would hand the GUI stale snapshots first, or drop the newest when full).

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace reachstim {

template <typename T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "the value crosses threads by copy");

 public:
  // Writer thread only; real-time safe, wait-free.
  void publish(const T& value) noexcept {
    slots_[back_] = value;
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) & kIndex;
  }
  // Reader thread only; real-time safe, wait-free. True and *out = the newest value when one was
  // published since the last call; false (out untouched) otherwise.
  bool take(T* out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) {
      return false;
    }
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    *out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::atomic<std::uint8_t> middle_{1};
  std::uint8_t back_ = 0;   // writer's slot
  std::uint8_t front_ = 2;  // reader's slot
};

}  // namespace reachstim
