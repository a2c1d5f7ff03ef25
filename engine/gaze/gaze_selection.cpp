#include "engine/gaze/gaze_selection.h"

#include "engine/gaze/gaze_layout.h"

#include <algorithm>

namespace reachstim::gaze {

namespace {

FixationSettings detectorSettings(const SelectionSettings& s, double dwell_s) {
  return FixationSettings{s.dispersion, dwell_s, s.max_gap_s};
}

SelectionSettings clamped(SelectionSettings s) {
  s.dispersion = std::max(0.0, s.dispersion);
  s.dwell_s = std::max(0.0, s.dwell_s);
  s.emergency_dwell_s = std::clamp(s.emergency_dwell_s, 0.0, s.dwell_s);
  s.max_gap_s = std::max(0.0, s.max_gap_s);
  return s;
}

bool hasEmergency(const std::vector<Target>& targets) {
  return std::any_of(targets.begin(), targets.end(),
                     [](const Target& t) { return t.kind == TargetKind::Emergency; });
}

}  // namespace

GazeSelection::GazeSelection(const SelectionSettings& settings) : targets_(controlTargets()) {
  setSettings(settings);
}

bool GazeSelection::setTargets(std::vector<Target> targets) {
  if (!hasEmergency(targets)) {
    return false;
  }
  const std::string pending_id = pending_ >= 0 ? targets_[pending_].id : std::string();
  targets_ = std::move(targets);
  pending_ = -1;
  for (std::size_t i = 0; i < targets_.size() && !pending_id.empty(); ++i) {
    if (targets_[i].id == pending_id) {
      pending_ = static_cast<int>(i);
    }
  }
  detector_.reset();
  emergency_detector_.reset();
  if (state_ == SelectionState::ConfirmingTarget && pending_ < 0) {
    setState(SelectionState::Workspace);
  } else if (state_ == SelectionState::ConfirmingStart && pending_ < 0) {
    setState(SelectionState::Standby);
  }
  return true;
}

void GazeSelection::setSettings(const SelectionSettings& settings) {
  settings_ = clamped(settings);
  detector_.setSettings(detectorSettings(settings_, settings_.dwell_s));
  emergency_detector_.setSettings(detectorSettings(settings_, settings_.emergency_dwell_s));
}

std::optional<Intent> GazeSelection::addSample(const GazeSample& sample) {
  // Emergency first and on its own detector: its dwell is shorter and it must win every tie.
  if (auto fixation = emergency_detector_.add(sample)) {
    if (const Target* target = hit(fixation->x, fixation->y, true)) {
      return select(*target, sample.time_s);
    }
    emergency_detector_.reset();  // consumed on nothing: a later look at the icon starts afresh
  }
  if (auto fixation = detector_.add(sample)) {
    if (const Target* target = hit(fixation->x, fixation->y, false)) {
      return select(*target, sample.time_s);
    }
    detector_.reset();
  }
  return std::nullopt;
}

bool GazeSelection::selectable(const Target& target) const {
  if (target.kind == TargetKind::Emergency) {
    return true;
  }
  switch (state_) {
    case SelectionState::Standby:
      return target.kind == TargetKind::Start;
    case SelectionState::ConfirmingStart:
    case SelectionState::ConfirmingTarget:
      return target.kind == TargetKind::Confirm || target.kind == TargetKind::Cancel;
    case SelectionState::Workspace:
      return isWorkspaceKind(target.kind) || target.kind == TargetKind::Cancel;
    case SelectionState::Question:
      return target.kind == TargetKind::Go || target.kind == TargetKind::Stop;
    case SelectionState::Busy:
    case SelectionState::EmergencyStopped:
      return false;
  }
  return false;
}

const Target* GazeSelection::hit(double x, double y, bool emergency) const {
  for (const Target& target : targets_) {
    const bool is_emergency = target.kind == TargetKind::Emergency;
    if (is_emergency == emergency && selectable(target) && target.rect.contains(x, y)) {
      return &target;
    }
  }
  return nullptr;
}

std::optional<Intent> GazeSelection::select(const Target& target, double time_s) {
  const int index = static_cast<int>(&target - targets_.data());
  const std::string pending_id = pending_ >= 0 ? targets_[pending_].id : std::string();
  switch (target.kind) {
    case TargetKind::Emergency:
      setState(SelectionState::EmergencyStopped);
      return Intent{IntentKind::EmergencyStop, target.id, false, time_s};
    case TargetKind::Start:
      pending_ = index;
      setState(SelectionState::ConfirmingStart);
      return std::nullopt;
    case TargetKind::Object:
    case TargetKind::BodySpot:
    case TargetKind::Action:
      pending_ = index;
      setState(SelectionState::ConfirmingTarget);
      return std::nullopt;
    case TargetKind::Confirm:
      if (state_ == SelectionState::ConfirmingStart) {
        setState(SelectionState::Workspace);
        return Intent{IntentKind::Start, pending_id, false, time_s};
      }
      setState(SelectionState::Busy);
      return Intent{IntentKind::TargetChosen, pending_id, false, time_s};
    case TargetKind::Cancel: {
      const bool back_to_workspace = state_ == SelectionState::ConfirmingTarget;
      setState(back_to_workspace ? SelectionState::Workspace : SelectionState::Standby);
      return Intent{IntentKind::Cancelled, pending_id, false, time_s};
    }
    case TargetKind::Go:
    case TargetKind::Stop:
      setState(SelectionState::Busy);
      return Intent{IntentKind::Answer, target.id, target.kind == TargetKind::Go, time_s};
  }
  return std::nullopt;
}

void GazeSelection::setState(SelectionState next) {
  state_ = next;
  if (next != SelectionState::ConfirmingStart && next != SelectionState::ConfirmingTarget) {
    pending_ = -1;
  }
  detector_.reset();
  emergency_detector_.reset();
}

void GazeSelection::showStandby() {
  setState(SelectionState::Standby);
}

bool GazeSelection::showWorkspace() {
  if (state_ == SelectionState::EmergencyStopped) {
    return false;
  }
  setState(SelectionState::Workspace);
  return true;
}

bool GazeSelection::showBusy() {
  if (state_ == SelectionState::EmergencyStopped) {
    return false;
  }
  setState(SelectionState::Busy);
  return true;
}

bool GazeSelection::askGoStop() {
  if (state_ == SelectionState::EmergencyStopped) {
    return false;
  }
  setState(SelectionState::Question);
  return true;
}

void GazeSelection::enterEmergencyStopped() {
  setState(SelectionState::EmergencyStopped);
}

std::optional<Intent> GazeSelection::trackerLost(double time_s) {
  const Target* pending = pendingTarget();
  const std::string id = pending ? pending->id : std::string();
  switch (state_) {
    case SelectionState::ConfirmingStart:
      setState(SelectionState::Standby);
      return Intent{IntentKind::Cancelled, id, false, time_s};
    case SelectionState::ConfirmingTarget:
      setState(SelectionState::Workspace);
      return Intent{IntentKind::Cancelled, id, false, time_s};
    default:
      detector_.reset();  // a dwell under way is forgotten: the gaze it measured is gone
      emergency_detector_.reset();
      return std::nullopt;
  }
}

const Target* GazeSelection::pendingTarget() const {
  return pending_ >= 0 ? &targets_[pending_] : nullptr;
}

DwellFeedback GazeSelection::dwell() const {
  if (auto window = emergency_detector_.candidate()) {
    if (const Target* target = hit(window->x, window->y, true)) {
      const double dwell = settings_.emergency_dwell_s;
      return {target, dwell > 0.0 ? std::min(1.0, window->duration_s / dwell) : 1.0};
    }
  }
  if (auto window = detector_.candidate()) {
    if (const Target* target = hit(window->x, window->y, false)) {
      const double dwell = settings_.dwell_s;
      return {target, dwell > 0.0 ? std::min(1.0, window->duration_s / dwell) : 1.0};
    }
  }
  return {};
}

const char* name(SelectionState state) {
  switch (state) {
    case SelectionState::Standby:
      return "standby";
    case SelectionState::ConfirmingStart:
      return "confirming_start";
    case SelectionState::Workspace:
      return "workspace";
    case SelectionState::ConfirmingTarget:
      return "confirming_target";
    case SelectionState::Busy:
      return "busy";
    case SelectionState::Question:
      return "question";
    case SelectionState::EmergencyStopped:
      return "emergency_stopped";
  }
  return "unknown";
}

const char* name(IntentKind kind) {
  switch (kind) {
    case IntentKind::Start:
      return "start";
    case IntentKind::TargetChosen:
      return "target_chosen";
    case IntentKind::Answer:
      return "answer";
    case IntentKind::Cancelled:
      return "cancelled";
    case IntentKind::EmergencyStop:
      return "emergency_stop";
  }
  return "unknown";
}

}  // namespace reachstim::gaze
