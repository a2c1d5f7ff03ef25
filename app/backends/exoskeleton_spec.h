#pragma once
// The exoskeleton device spec of BackendOptions::exoskeleton: when set, the bundle's exoskeleton is
// replaced by that device whatever the backend (so the virtual patient can stimulate while the real
// exoskeleton board reads the encoders, and later the hardware stimulator joins the same way).
//
//   exoboard:PORT[@BAUD]   the microcontroller board of docs/EXOBOARD_PROTOCOL.md on a serial port,
//                          e.g. exoboard:/dev/ttyACM0 or exoboard:ttyUSB0@460800 (default 115200 baud)
//
// Threads: any thread that is not the tick; allocates, and opening a port blocks up to about a second.

#include "app/bedside/backends.h"
#include "engine/common/result.h"

#include <string>
#include <vector>

namespace reachstim::backends {

// The exoskeleton specs this build knows, for --help texts and error messages.
std::vector<std::string> knownExoskeletonSpecs();

// `bundle` with its exoskeleton replaced by the device of `spec` (and its report, device_report.h), and
// without the simulated hands (they move the virtual arm, not this one); the bundle unchanged when `spec`
// is empty or `bundle` is an error. The error names the spec and what was wrong (unknown kind, bad baud
// rate, the port or the board not answering).
Result<bedside::Backends> withExoskeleton(Result<bedside::Backends> bundle, const std::string& spec);

}  // namespace reachstim::backends
