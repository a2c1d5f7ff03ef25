#pragma once
// Per-muscle stimulation bounds found in the set-up session (paper section 2.3): the charge at the
// onset of a visible contraction (required for the medial deltoid's lower bound, section 2.5.2) and the
// maximum tolerated charge, which bounds every path that can stimulate.

#include "engine/common/arm.h"

#include <array>

namespace reachstim {

struct MuscleCalibration {
  double threshold_uC = 0.0;  // onset of visible motion
  double max_uC = 0.0;        // maximum tolerated
};

using StimulationCalibration = std::array<MuscleCalibration, kMuscleCount>;

inline const MuscleCalibration& muscle(const StimulationCalibration& c, Muscle m) { return c[index(m)]; }

}  // namespace reachstim
