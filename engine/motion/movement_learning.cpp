#include "engine/motion/movement_learning.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace reachstim::motion {

bool MovementLearning::bindTask(std::string_view taskName) {
  const std::size_t n = std::min(taskName.size(), task_.size() - 1);
  if (std::strncmp(task_.data(), taskName.data(), n) == 0 && task_[n] == '\0') {
    return false;
  }
  clear();
  std::memcpy(task_.data(), taskName.data(), n);
  task_[n] = '\0';
  return true;
}

void MovementLearning::clear() {
  table_ = {};
  offsets_ = {};
  task_ = {};
  updates_ = 0;
}

LearnedStart* MovementLearning::slot(int movement, int joint) {
  if (movement < 0 || movement >= kMaxMovements || joint < 0 || joint >= static_cast<int>(kJointCount)) {
    return nullptr;
  }
  return &table_[static_cast<std::size_t>(movement)][static_cast<std::size_t>(joint)];
}

const LearnedStart* MovementLearning::find(int movement, int joint) const {
  auto* self = const_cast<MovementLearning*>(this);
  const LearnedStart* s = self->slot(movement, joint);
  return s && s->known ? s : nullptr;
}

void MovementLearning::learn(int movement, int joint, double onset_uC, double gain, double lo_uC,
                             double hi_uC) {
  LearnedStart* s = slot(movement, joint);
  if (!s || !std::isfinite(onset_uC) || !(lo_uC <= hi_uC)) {
    return;
  }
  const double next = s->known ? s->start_uC + gain * (onset_uC - s->start_uC) : onset_uC;
  s->start_uC = std::clamp(next, lo_uC, hi_uC);
  s->known = true;
  ++s->updates;
  ++updates_;
}

void MovementLearning::backOff(int movement, int joint, double default_uC) {
  LearnedStart* s = slot(movement, joint);
  if (!s || !s->known || !std::isfinite(default_uC)) {
    return;
  }
  s->start_uC = 0.5 * (s->start_uC + default_uC);  // between two values that were both within range
  ++s->updates;
  ++updates_;
}

const LearnedOffset* MovementLearning::trackerOffset(int movement) const {
  if (movement < 0 || movement >= kMaxMovements) {
    return nullptr;
  }
  const LearnedOffset& o = offsets_[static_cast<std::size_t>(movement)];
  return o.known ? &o : nullptr;
}

void MovementLearning::learnTrackerOffset(int movement, const std::array<double, 3>& offset_m, double max_m) {
  const double norm =
      std::sqrt(offset_m[0] * offset_m[0] + offset_m[1] * offset_m[1] + offset_m[2] * offset_m[2]);
  if (movement < 0 || movement >= kMaxMovements || !std::isfinite(norm) || norm > max_m) {
    return;
  }
  offsets_[static_cast<std::size_t>(movement)] = LearnedOffset{true, offset_m};
  ++updates_;
}

}  // namespace reachstim::motion
