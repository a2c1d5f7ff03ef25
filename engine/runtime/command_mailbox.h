#pragma once
// Commands from the GUI, the command line, the gaze screen or the UDP link into the tick
// (ARCHITECTURE.md "One tick", step 1). Plain fixed-size structs in an SpscQueue: the tick drains
// them at its start without locks or allocation. Several producer threads may post: they take a
// producer-side mutex among themselves, which the tick never touches, so the tick never waits.
//
// The emergency stop does NOT go through here: it is the EmergencyStop flag
// (engine/safety/emergency_stop.h), which any thread raises directly and the tick polls at its start,
// so a full mailbox can never delay a stop.

#include "engine/runtime/spsc_queue.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace reachstim {

// Kinds below kFirstTaskCommand are the runtime's own; the task logic numbers its commands from there.
enum class CommandKind : std::uint16_t {
  None = 0,
  TherapistReset = 1,  // leave the latched safe state (SafetySupervisor::therapistReset)
};
inline constexpr std::uint16_t kFirstTaskCommand = 100;

struct Command {
  std::uint16_t kind = static_cast<std::uint16_t>(CommandKind::None);  // CommandKind or a task code
  std::int32_t argument = -1;                                          // e.g. a target index
  std::array<double, 3> values{};                                      // e.g. a position, m
  double posted_s = 0.0;                                               // sender's time stamp, s

  // Any thread; real-time safe.
  static Command of(CommandKind k) {
    Command c;
    c.kind = static_cast<std::uint16_t>(k);
    return c;
  }
  // Any thread; real-time safe.
  bool is(CommandKind k) const { return kind == static_cast<std::uint16_t>(k); }
};

template <std::size_t Capacity = 64>
class CommandMailbox {
 public:
  // Any thread except the tick; not real-time safe (takes the producer mutex). false when full:
  // the caller tells the user the command was refused.
  bool post(const Command& command) {
    std::lock_guard<std::mutex> lock(producers_);
    return queue_.tryPush(command);
  }
  // Tick thread only; real-time safe. Moves up to max waiting commands into out, oldest first.
  std::size_t drain(Command* out, std::size_t max) noexcept { return queue_.popBatch(out, max); }
  // Any thread; real-time safe. Commands refused because the mailbox was full.
  std::uint64_t refused() const noexcept { return queue_.dropped(); }

 private:
  std::mutex producers_;
  SpscQueue<Command, Capacity> queue_;
};

}  // namespace reachstim
