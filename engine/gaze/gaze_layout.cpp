#include "engine/gaze/gaze_layout.h"

namespace reachstim::gaze {

std::vector<Target> controlTargets() {
  return {
      {kEmergencyId, TargetKind::Emergency, kEmergencyRect},
      {kStartId, TargetKind::Start, kStartRect},
      {kConfirmId, TargetKind::Confirm, kConfirmRect},
      {kCancelId, TargetKind::Cancel, kCancelRect},
      {kGoId, TargetKind::Go, kGoRect},
      {kStopId, TargetKind::Stop, kStopRect},
  };
}

const char* name(TargetKind kind) {
  switch (kind) {
    case TargetKind::Object:
      return "object";
    case TargetKind::BodySpot:
      return "body_spot";
    case TargetKind::Action:
      return "action";
    case TargetKind::Start:
      return "start";
    case TargetKind::Confirm:
      return "confirm";
    case TargetKind::Cancel:
      return "cancel";
    case TargetKind::Go:
      return "go";
    case TargetKind::Stop:
      return "stop";
    case TargetKind::Emergency:
      return "emergency";
  }
  return "unknown";
}

}  // namespace reachstim::gaze
