#pragma once
// The one place that turns a backend choice into devices: `--backend sim` (the default) is the virtual
// patient of devices/sim, whose stimulator or exoskeleton a device spec may replace; `hardware` is only
// the devices of the stimulator and exoskeleton specs (both required), with no clock, hands, cues or
// objects and, without a `tracker` spec, a tracker that never sees the hand. A `tracker` spec makes the
// colour-marker camera the tracker and object locator of either backend (tracker_spec.h). Front ends include
// this header, never a backend's own.
//
// Threads: any thread that is not the tick; allocates.

#include "app/bedside/backends.h"
#include "engine/common/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace reachstim::backends {

struct BackendOptions {
  std::string backend = "sim";  // the backend spec of --backend and the settings
  std::string subject = "S1";   // sim: the virtual patient preset (S1..S5)
  std::uint64_t seed = 1;       // sim: its noise
  std::string stimulator;       // --stimulator SPEC (stimulator_spec.h); empty: the backend's own
  std::string exoskeleton;      // when set, replaces the backend's exoskeleton (exoskeleton_spec.h)
  std::string tracker;          // when set, the camera replaces the backend's tracker (tracker_spec.h)
};

// The backend specs this build knows, for --help texts and error messages.
std::vector<std::string> knownBackends();
// The devices of `options.backend`, owned by the result (Backends::owner). The error says what was wrong
// (an unknown spec lists the known ones; an unknown subject lists the presets). A non-empty
// `options.stimulator` replaces the bundle's stimulator (stimulator_spec.h).
Result<bedside::Backends> makeBackends(const BackendOptions& options);

}  // namespace reachstim::backends
