#pragma once
// The faults of a drill (`reachstim-cli trial --fault KIND@T`, docs/SAFETY.md "Faults from the command
// line"): the one parser of a fault's text, and the schedule the trial loop applies at the first tick
// whose task time is >= T.

#include "devices/interfaces/fault_drill.h"
#include "engine/common/result.h"
#include "engine/safety/emergency_stop.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace reachstim::bedside {

// The fault kinds by their command-line names, for menus that offer them (the GUI's fault drill).
struct FaultKindName {
  std::string_view name;  // "brake_open"
  FaultKind kind;
  int joint;  // 0: takes no joint, 1: an optional one, 2: a required one
};
// Any thread; pure.
std::span<const FaultKindName> faultKinds();
// Any thread; allocates. The fault as parseFaultSpec() reads it, without the time ("brake_open:theta_u").
std::string faultText(const FaultSpec& spec);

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
  // Outside the tick; allocates. `drill` may be null only when every fault is an EStop. Room is made for
  // `capacity` faults in all (at least the ones given), so add() never allocates.
  FaultSchedule(std::vector<FaultSpec> faults, FaultDrill* drill, EmergencyStop& emergencyStop,
                std::size_t capacity = 0);
  // Tick thread; real-time safe. One more fault, in time order among those not injected yet; false when
  // the room made by the constructor is used up.
  bool add(const FaultSpec& fault) noexcept;
  // Tick thread, before the tick's step; real-time safe. Injects every fault due at `now_s` not injected
  // yet (the emergency stop is raised with EStopSource::Button); returns how many, the last into `last`.
  std::size_t apply(double now_s, FaultSpec* last = nullptr) noexcept;
  // Tick thread, after the trial; real-time safe. The drill's faults repaired; those not injected yet
  // are dropped.
  void clear() noexcept;

 private:
  std::vector<FaultSpec> faults_;  // by time
  std::size_t next_ = 0;
  FaultDrill* drill_;
  EmergencyStop& emergencyStop_;
};

}  // namespace reachstim::bedside
