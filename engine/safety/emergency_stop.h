#pragma once
// The emergency-stop request: one lock-free atomic word that any thread -- the GUI button, the gaze
// icon (paper 2.1: "continuously selectable to allow the user to stop"), the keyboard, the UDP
// link, even a signal handler -- can raise at any moment, and that the tick polls at its start.
// Each source sets its own bit, so the record says who stopped the arm. Raising never blocks and
// never allocates; a lock-free std::atomic is async-signal-safe.

#include <atomic>
#include <cstdint>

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

  // Any thread, including signal handlers; real-time safe, lock-free.
  void raise(EStopSource source) noexcept {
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

  std::atomic<std::uint32_t> sources_{0};  // one bit per EStopSource
  std::atomic<std::uint8_t> first_{kNone};
};

}  // namespace reachstim
