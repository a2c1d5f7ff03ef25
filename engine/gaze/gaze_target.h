#pragma once
// What the user can look at on the eye-tracker screen: rectangles with an id and a kind. Coordinates are
// whatever the gaze samples use (normalised screen coordinates in ReachStim: x right, y down, 0..1).

#include <string>

namespace reachstim::gaze {

enum class TargetKind {
  Object,    // a tracked object on the table (cup, alarm button)
  BodySpot,  // a spot on the user's body (mouth, knee)
  Action,    // an action without an object (rest)
  Start,     // the standby screen's START icon
  Confirm,   // confirm the pending selection
  Cancel,    // cancel the pending selection; in the workspace, back to standby
  Go,        // answer GO to a question
  Stop,      // answer STOP to a question
  Emergency  // stops everything; top-left, selectable in every state, no confirmation
};

struct Rect {
  double x = 0.0;  // left
  double y = 0.0;  // top
  double w = 0.0;
  double h = 0.0;
  // Any thread; real-time safe. Edges included.
  bool contains(double px, double py) const { return px >= x && px <= x + w && py >= y && py <= y + h; }
};

struct Target {
  std::string id;  // stable name the intents carry ("cup", "mouth", "start", ...)
  TargetKind kind = TargetKind::Object;
  Rect rect;
};

// True for the kinds shown in the workspace (objects, body spots, actions). Any thread; real-time safe.
constexpr bool isWorkspaceKind(TargetKind kind) {
  return kind == TargetKind::Object || kind == TargetKind::BodySpot || kind == TargetKind::Action;
}

// Log/report name of a kind ("object", "emergency", ...). Any thread; real-time safe.
const char* name(TargetKind kind);

}  // namespace reachstim::gaze
