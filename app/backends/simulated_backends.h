#pragma once
// The virtual patient as a Backends bundle: every device and every capability it has. For the factory,
// and for tests and benchmarks that keep the patient themselves (to inject faults or read the truth).
// Threads: outside the tick.

#include "app/bedside/backends.h"
#include "devices/sim/virtual_patient.h"

namespace reachstim::backends {

// Does not own the patient: it must outlive every user of the bundle.
bedside::Backends simulatedBackends(sim::VirtualPatient& patient);

}  // namespace reachstim::backends
