#pragma once
// Fixed-capacity, lock-free single-producer/single-consumer ring. This is how records leave the
// real-time tick (ARCHITECTURE.md "Publish"; STYLE.md item 6): the producer never blocks and never
// allocates, and a push into a full ring fails and is counted in dropped(), so loss is never silent
// (STYLE.md 8.3 "drop display samples and count the drops").
//
// Exactly one thread may push and exactly one (other or same) thread may pop. Storage lives inside
// the object: a big ring should be created with std::make_unique before the tick starts.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace reachstim {

// Fixed 64 rather than std::hardware_destructive_interference_size: GCC warns that the latter may
// differ between compiler versions, which would change this header's layout (-Winterference-size).
inline constexpr std::size_t kCacheLineBytes = 64;

template <typename T, std::size_t Capacity>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<T>, "SpscQueue carries plain values that cross threads");
  static_assert(std::is_default_constructible_v<T>, "SpscQueue pre-constructs its slots");
  static_assert(Capacity > 0 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");
  static_assert(std::atomic<std::size_t>::is_always_lock_free);

 public:
  SpscQueue() = default;
  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  // Producer thread only; real-time safe, wait-free. false (and dropped()+1) when the ring is full.
  bool tryPush(const T& value) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - headCache_ == Capacity) {
      headCache_ = head_.load(std::memory_order_acquire);  // refresh only when the ring looks full
      if (tail - headCache_ == Capacity) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[tail & kMask] = value;
    tail_.store(tail + 1, std::memory_order_release);  // publishes the slot to the consumer
    return true;
  }

  // Consumer thread only; real-time safe, wait-free. false when the ring is empty.
  bool tryPop(T& out) noexcept { return popBatch(&out, 1) == 1; }

  // Consumer thread only; real-time safe. Copies up to max oldest values into out, returns how many.
  std::size_t popBatch(T* out, std::size_t max) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (tailCache_ - head < max) {
      tailCache_ = tail_.load(std::memory_order_acquire);
    }
    const std::size_t available = tailCache_ - head;
    const std::size_t n = available < max ? available : max;
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = slots_[(head + i) & kMask];
    }
    if (n > 0) {
      head_.store(head + n, std::memory_order_release);  // hands the slots back to the producer
    }
    return n;
  }

  // Any thread; real-time safe. Exact when called by the producer or consumer with the other idle,
  // otherwise a snapshot that may be stale by the time it is used.
  std::size_t sizeApprox() const noexcept {
    const std::size_t head = head_.load(std::memory_order_acquire);
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    const std::size_t size = tail - head;      // unsigned wrap-around keeps this right
    return size > Capacity ? Capacity : size;  // head is read first, so only overcount
  }

  // Any thread; real-time safe. Pushes refused because the ring was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

  // Any thread; real-time safe.
  static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  static constexpr std::size_t kMask = Capacity - 1;

  // head_ (consumer-owned) and tail_ (producer-owned) each sit on their own cache line, together
  // with the owner's private copy of the other index, so the two threads do not false-share.
  alignas(kCacheLineBytes) std::atomic<std::size_t> head_{0};
  std::size_t tailCache_ = 0;  // consumer's last view of tail_
  alignas(kCacheLineBytes) std::atomic<std::size_t> tail_{0};
  std::size_t headCache_ = 0;              // producer's last view of head_
  std::atomic<std::uint64_t> dropped_{0};  // written by the producer only
  alignas(kCacheLineBytes) std::array<T, Capacity> slots_{};
};

}  // namespace reachstim
