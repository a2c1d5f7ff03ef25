#pragma once
// The faults of a drill (`reachstim-cli trial --fault KIND@T`, docs/SAFETY.md "Faults from the command
// line"): the one parser of a fault's text, and the schedule the trial loop applies at the first tick
// whose task time is >= T.

#include "devices/interfaces/fault_drill.h"
#include "engine/common/result.h"
#include "engine/safety/emergency_stop.h"

#include <string>
#include <string_view>
#include <vector>

namespace reachstim::bedside {

// Any thread; pure; allocates. "KIND@T": estop, encoder_freeze, encoder_nan[:JOINT],
// encoder_jump[:JOINT], stim_no_ack, stim_unplugged, brake_open:JOINT, extra_load:JOINT:NM, tracker_lost;
// JOINT is theta_u, phi_u or theta_f (default theta_u where optional), NM a finite torque in Nm, T a finite
// time >= 0 in s. Anything else is an error that says what is wrong.
Result<FaultSpec> parseFaultSpec(std::string_view text);

// Any thread. Whether the fault endangers the user, so that the run must stop in the safe state
// (everything but tracker_lost, which only measures, and extra_load, which may be carried).
bool endangersUser(FaultKind kind);

class FaultSchedule {
 public:
  // Outside the tick; allocates. `drill` may be null only when every fault is an EStop.
  FaultSchedule(std::vector<FaultSpec> faults, FaultDrill* drill, EmergencyStop& emergencyStop);
  // Tick thread, before the tick's step; real-time safe. Injects every fault due at `now_s` not injected
  // yet (the emergency stop is raised with EStopSource::Button).
  void apply(double now_s) noexcept;
  // Tick thread, after the trial; real-time safe. The drill's faults repaired.
  void clear() noexcept;

 private:
  std::vector<FaultSpec> faults_;  // by time
  std::size_t next_ = 0;
  FaultDrill* drill_;
  EmergencyStop& emergencyStop_;
};

}  // namespace reachstim::bedside
