#pragma once
// Something outside the bedside that commands a running trial from its own thread: the MUNDUS module
// link (app/link, docs/MODULE_LINK.md). It posts into the ArmSystem's mailbox and raises the emergency
// stop like the button; it never runs in the tick.
//
// Threads: attach() and detach() on the thread that runs the trial, around the runner; the commander's
// own thread in between.

#include "engine/common/telemetry.h"

#include <functional>
#include <string>
#include <vector>

namespace reachstim {
class EmergencyStop;
}

namespace reachstim::bedside {

class ArmSystem;

class TrialCommander {
 public:
  virtual ~TrialCommander() = default;
  // The system is loaded and about to run; `taskClock` says now on the ticks' clock (s, any thread).
  // `system` and `stop` outlive the matching detach().
  virtual void attach(ArmSystem& system, EmergencyStop& stop, std::function<double()> taskClock) = 0;
  // The runner has stopped: the commander lets go of the system and hands over the events it recorded
  // meanwhile (stamped on the task clock) for the trial's record.
  virtual std::vector<Event> detach() = 0;
};

}  // namespace reachstim::bedside
