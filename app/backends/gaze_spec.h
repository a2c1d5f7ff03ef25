#pragma once
// The gaze source spec of `reachstim --gaze SPEC` (and the setting devices/gaze):
//
//   mouse                               the pointer on the gaze screen is the gaze (the default)
//   pupil:tcp://HOST:PORT[/SURFACE]     Pupil Core: Pupil Remote at HOST:PORT (Pupil's default port is
//                                       50020), gaze on the surface SURFACE (default "screen"),
//                                       devices/eye_tracker/pupil_client.h
//
// Threads: any thread that is not the tick; allocates; opening Pupil waits up to about two seconds.

#include "devices/eye_tracker/pupil_client.h"
#include "devices/interfaces/gaze_source.h"
#include "engine/common/result.h"

#include <memory>
#include <optional>
#include <string>

namespace reachstim::backends {

// The Pupil options of a `pupil:` spec; nothing for `mouse` or an empty spec; an error otherwise.
Result<std::optional<pupil::PupilOptions>> parseGazeSpec(const std::string& spec);

// The source of `spec`: nullptr for the mouse, the connected Pupil client otherwise.
Result<std::unique_ptr<GazeSource>> makeGazeSource(const std::string& spec);

}  // namespace reachstim::backends
