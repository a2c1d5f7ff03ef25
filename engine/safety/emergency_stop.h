#pragma once
// The emergency-stop request: one lock-free atomic word that any thread -- the GUI button, the gaze
// icon (paper 2.1: "continuously selectable to allow the user to stop"), the keyboard, the UDP
// link, even a signal handler -- can raise at any moment, and that the tick polls at its start.
// Each source sets its own bit, so the record says who stopped the arm. Raising never blocks and
// never allocates.
//
// The immediate path: the stop must not wait up to a tick for the supervisor (ARCHITECTURE.md
// "Safety is part of the tick"). Stop reactions registered with addReaction() (the stimulator's
// stopAll(), the exoskeleton's lockAllBrakes(); SupervisedStep registers its devices) run on the
// raising thread inside raise(), right after the flag is set. The tick still latches as before
// (event, zero charge, locked brakes) in the tick that sees the flag.
//
// Which raise where:
//   raise()                   any thread that is not a signal handler; runs the reactions, which are
//                             real-time safe but may take a short lock (a device's handoff mutex);
//   raiseFromSignalHandler()  inside a signal handler: the flag only (a lock-free atomic is
//                             async-signal-safe, a mutex is not); the devices stop in the next tick.
//                             Prefer a thread that waits for the signal (sigwait) and calls raise().

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace reachstim {

enum class EStopSource : std::uint8_t {
  Button = 0,    // the on-screen emergency button
  GazeIcon = 1,  // the always-visible emergency icon on the gaze screen
  Keyboard = 2,
  Udp = 3,       // a stop message from another module
  Software = 4,  // the application itself (e.g. a device backend that lost its link)
};
inline constexpr std::uint8_t kEStopSourceCount = 5;

// Any thread; real-time safe.
constexpr const char* name(EStopSource source) {
  switch (source) {
    case EStopSource::Button:
      return "button";
    case EStopSource::GazeIcon:
      return "gaze icon";
    case EStopSource::Keyboard:
      return "keyboard";
    case EStopSource::Udp:
      return "udp";
    case EStopSource::Software:
      return "software";
  }
  return "unknown";
}

class EmergencyStop {
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free, "needed for async-signal safety");

 public:
  EmergencyStop() = default;
  EmergencyStop(const EmergencyStop&) = delete;
  EmergencyStop& operator=(const EmergencyStop&) = delete;

  // A stop reaction: called with its context on the raising thread. Must be real-time safe, must not
  // raise again, and the context must outlive every raise().
  using Reaction = void (*)(void* context) noexcept;
  static constexpr std::size_t kMaxReactions = 8;

  // Any thread but the tick, before or while others raise; not real-time safe. Registers `reaction`
  // (ignored when the same reaction and context are registered already); false when full.
  bool addReaction(Reaction reaction, void* context) noexcept {
    std::lock_guard lock(addMutex_);  // among adders only: raise() never takes it
    const std::size_t n = reactionCount_.load(std::memory_order_relaxed);
    for (std::size_t i = 0; i < n; ++i) {
      if (reactions_[i].reaction == reaction && reactions_[i].context == context) {
        return true;
      }
    }
    if (n == kMaxReactions) {
      return false;
    }
    reactions_[n] = {reaction, context};
    reactionCount_.store(n + 1, std::memory_order_release);  // publishes the slot to raise()
    return true;
  }

  // Any thread except signal handlers; real-time safe, never allocates. Sets the flag, then runs every
  // registered reaction on this thread (the devices stop now, not at the next tick).
  void raise(EStopSource source) noexcept {
    raiseFromSignalHandler(source);
    const std::size_t n = reactionCount_.load(std::memory_order_acquire);
    for (std::size_t i = 0; i < n; ++i) {
      reactions_[i].reaction(reactions_[i].context);
    }
  }
  // Any thread, including signal handlers; lock-free and async-signal-safe. The flag only: the tick
  // stops the devices when it sees it (within one tick).
  void raiseFromSignalHandler(EStopSource source) noexcept {
    std::uint8_t none = kNone;
    first_.compare_exchange_strong(none, static_cast<std::uint8_t>(source), std::memory_order_relaxed);
    sources_.fetch_or(bit(source), std::memory_order_release);
  }
  // Any thread; real-time safe. true while any source's request has not been cleared.
  bool raised() const noexcept { return sources_.load(std::memory_order_acquire) != 0; }
  // Any thread; real-time safe. Whether this source has raised the stop.
  bool raisedBy(EStopSource source) const noexcept {
    return (sources_.load(std::memory_order_acquire) & bit(source)) != 0;
  }
  // Any thread; real-time safe. The source that raised it first since the last clear() (only
  // meaningful while raised(); if a raise races with clear(), the lowest-numbered raised source).
  EStopSource firstSource() const noexcept {
    const std::uint32_t bits = sources_.load(std::memory_order_acquire);
    const std::uint8_t first = first_.load(std::memory_order_relaxed);
    if (first != kNone && (bits & (1u << first)) != 0) {
      return static_cast<EStopSource>(first);
    }
    for (std::uint8_t s = 0; s < kEStopSourceCount; ++s) {
      if (bits & (1u << s)) {
        return static_cast<EStopSource>(s);
      }
    }
    return EStopSource::Software;
  }
  // Tick thread only, as part of SafetySupervisor::therapistReset(); real-time safe.
  void clear() noexcept {
    sources_.store(0, std::memory_order_release);
    first_.store(kNone, std::memory_order_relaxed);
  }

 private:
  static constexpr std::uint32_t bit(EStopSource source) { return 1u << static_cast<std::uint8_t>(source); }
  static constexpr std::uint8_t kNone = 0xFF;
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free, "needed for async-signal safety");

  struct Registered {
    Reaction reaction = nullptr;
    void* context = nullptr;
  };

  std::atomic<std::uint32_t> sources_{0};  // one bit per EStopSource
  std::atomic<std::uint8_t> first_{kNone};
  // Slots [0, reactionCount_) are written before the count is published and never change afterwards.
  std::array<Registered, kMaxReactions> reactions_{};
  std::atomic<std::size_t> reactionCount_{0};
  std::mutex addMutex_;
};

}  // namespace reachstim
