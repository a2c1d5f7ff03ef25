#pragma once
// The emergency stop's immediate path for a set of devices: their any-thread stops registered as
// reactions of an EmergencyStop (engine/safety/emergency_stop.h), so EmergencyStop::raise() stops
// stimulation and locks the brakes from the raising thread at once instead of at the next tick.
// SupervisedStep registers its devices this way; a tool without a supervised step (the bench `stim`
// command) registers its stimulator alone.
//
// Threads: any thread but the tick; not real-time safe (registration takes the flag's adder mutex).

#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/stimulator.h"
#include "engine/safety/emergency_stop.h"

namespace reachstim::bedside {

// Stimulation off first, then the brakes (`exoskeleton` may be null). Registering the same devices again
// changes nothing. The devices must outlive every raise of `stop`.
void addStopReactions(EmergencyStop& stop, Stimulator& stimulator, Exoskeleton* exoskeleton);

}  // namespace reachstim::bedside
