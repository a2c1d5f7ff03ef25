#pragma once
// `--stimulator SPEC`: a real stimulator in place of the backend's own, e.g. the virtual arm with a
// RehaStim 1 on the bench. SPEC is KIND:PORT, PORT a serial device path; the kinds:
//   rehastim1:PORT   RehaStim 1 over ScienceMode 1 (devices/sciencemode1)
//   rehastim2:PORT   RehaStim 2 over ScienceMode 2 (devices/sciencemode2)
//   rehamove3:PORT   RehaMove 3 / P24 over ScienceMode 4 mid level (devices/sciencemode4)
//
// Threads: any thread that is not the tick; allocates.

#include "app/bedside/backends.h"
#include "engine/common/result.h"

#include <memory>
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
// How a stimulator is opened beyond its spec.
struct StimulatorOpenOptions {
  int ack_timeout_ms = 0;  // the acknowledgement wait of one command; 0: the device's default
};
// The stimulator `spec` names, opened and initialised; the error names the spec and what was wrong.
Result<std::shared_ptr<Stimulator>> openStimulator(const std::string& spec,
                                                   const StimulatorOpenOptions& options = {});
// `backends` with its stimulator replaced by the one `spec` names (opened and initialised), with its
// report (device_report.h). The patient
// cues go too: the virtual patient no longer receives the charges, so what it shows would be wrong.
Result<bedside::Backends> withStimulator(bedside::Backends backends, const std::string& spec);

}  // namespace reachstim::backends
