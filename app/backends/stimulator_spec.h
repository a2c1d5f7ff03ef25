#pragma once
// `--stimulator SPEC`: a real stimulator in place of the backend's own, e.g. the virtual arm with a
// RehaStim 1 on the bench. SPEC is KIND:PORT; the kinds are listed by knownStimulators().
//   rehastim1:PORT   RehaStim 1 over ScienceMode 1 (devices/sciencemode1), PORT a serial device path
//   rehastim2:PORT, rehamove3:PORT   not implemented yet (refused with that message)
//
// Threads: any thread that is not the tick; allocates.

#include "app/bedside/backends.h"
#include "engine/common/result.h"

#include <string>
#include <vector>

namespace reachstim::backends {

struct StimulatorSpec {
  std::string kind;  // "rehastim1"
  std::string port;  // "/dev/ttyUSB0"
};

// The specs this build implements, for --help texts and error messages ("rehastim1:PORT").
std::vector<std::string> knownStimulators();
// Splits and checks `spec`; the error names the spec and lists the known kinds.
Result<StimulatorSpec> parseStimulatorSpec(const std::string& spec);
// `backends` with its stimulator replaced by the one `spec` names (opened and initialised), with its
// report (device_report.h). The patient
// cues go too: the virtual patient no longer receives the charges, so what it shows would be wrong.
Result<bedside::Backends> withStimulator(bedside::Backends backends, const std::string& spec);

}  // namespace reachstim::backends
