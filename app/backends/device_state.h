#pragma once
// How a bundle's hardware devices are doing, for the messages after a trial that ended in the safe state:
// which device it was and what happened to it. The factory is the one place that knows the concrete
// devices, so the question is answered here (the bedside layer sees only the interfaces).
//
// Threads: any thread but the tick; allocates.

#include "app/bedside/backends.h"

#include <string>

namespace reachstim::backends {

enum class Device { Stimulator, Exoskeleton };

struct DeviceState {
  std::string description;  // "RehaStim 1 on /dev/pts/3: disconnected (...)"; the bundle's text if simulated
  bool lost = false;        // a hardware device whose port is gone
};

DeviceState deviceState(const bedside::Backends& backends, Device device);

}  // namespace reachstim::backends
