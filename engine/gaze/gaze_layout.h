#pragma once
// The fixed controls of the eye-tracker screen in normalised coordinates (x right, y down, 0..1): the
// emergency icon in the top-left corner (paper section 2.1), START in the middle of the standby screen,
// CONFIRM/CANCEL in a bar under the workspace, GO/STOP as two large icons under the question text.
// The workspace (objects, body spots, actions) fills the area between the top row and the bar.

#include "engine/gaze/gaze_target.h"

#include <vector>

namespace reachstim::gaze {

inline constexpr Rect kEmergencyRect{0.0, 0.0, 0.14, 0.18};
inline constexpr Rect kStartRect{0.35, 0.33, 0.30, 0.34};
inline constexpr Rect kConfirmRect{0.18, 0.82, 0.28, 0.16};
inline constexpr Rect kCancelRect{0.54, 0.82, 0.28, 0.16};
inline constexpr Rect kGoRect{0.12, 0.40, 0.32, 0.40};
inline constexpr Rect kStopRect{0.56, 0.40, 0.32, 0.40};
inline constexpr Rect kWorkspaceArea{0.16, 0.20, 0.80, 0.60};

// Ids of the fixed controls; the intents carry them.
inline constexpr const char* kEmergencyId = "emergency";
inline constexpr const char* kStartId = "start";
inline constexpr const char* kConfirmId = "confirm";
inline constexpr const char* kCancelId = "cancel";
inline constexpr const char* kGoId = "go";
inline constexpr const char* kStopId = "stop";

// The six fixed controls at the rectangles above. Any thread; allocates.
std::vector<Target> controlTargets();

}  // namespace reachstim::gaze
