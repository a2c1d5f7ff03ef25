#include "app/bedside/fault_schedule.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace reachstim::bedside {

namespace {

Result<double> finiteNumber(std::string_view text, std::string_view what) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end || !std::isfinite(value)) {
    return Error{std::string(what) + " '" + std::string(text) + "' is not a finite number"};
  }
  return value;
}

Result<Joint> jointNamed(std::string_view text) {
  for (Joint j : kAllJoints) {
    if (name(j) == text) {
      return j;
    }
  }
  return Error{"unknown joint '" + std::string(text) + "' (theta_u, phi_u or theta_f)"};
}

constexpr FaultKindName kKinds[] = {
    {"estop", FaultKind::EStop, 0},
    {"encoder_freeze", FaultKind::EncoderFreeze, 0},
    {"encoder_nan", FaultKind::EncoderNan, 1},
    {"encoder_jump", FaultKind::EncoderJump, 1},
    {"stim_no_ack", FaultKind::StimNoAck, 0},
    {"stim_unplugged", FaultKind::StimUnplugged, 0},
    {"brake_open", FaultKind::BrakeOpen, 2},
    {"extra_load", FaultKind::ExtraLoad, 2},
    {"tracker_lost", FaultKind::TrackerLost, 0},
};

}  // namespace

std::span<const FaultKindName> faultKinds() {
  return kKinds;
}

std::string faultText(const FaultSpec& spec) {
  const auto* kind = std::find_if(std::begin(kKinds), std::end(kKinds),
                                  [&](const FaultKindName& k) { return k.kind == spec.kind; });
  std::string text(kind->name);
  if (kind->joint != 0) {
    text += ':' + std::string(name(spec.joint));
  }
  if (spec.kind == FaultKind::ExtraLoad) {
    char torque[32];
    std::snprintf(torque, sizeof torque, ":%g", spec.torque_Nm);
    text += torque;
  }
  return text;
}

Result<FaultSpec> parseFaultSpec(std::string_view text) {
  const std::string whole(text);
  const auto at = text.rfind('@');
  if (at == std::string_view::npos) {
    return Error{"fault '" + whole + "' must be KIND@T (T in s on the task clock)"};
  }
  auto time = finiteNumber(text.substr(at + 1), "the time");
  if (!time) {
    return Error{"fault '" + whole + "': " + time.error()};
  }
  if (*time < 0.0) {
    return Error{"fault '" + whole + "': the time must be >= 0 s"};
  }
  std::vector<std::string_view> parts;
  std::string_view rest = text.substr(0, at);
  for (auto colon = rest.find(':'); colon != std::string_view::npos; colon = rest.find(':')) {
    parts.push_back(rest.substr(0, colon));
    rest.remove_prefix(colon + 1);
  }
  parts.push_back(rest);

  const auto* kind = std::find_if(std::begin(kKinds), std::end(kKinds),
                                  [&](const FaultKindName& k) { return k.name == parts[0]; });
  if (kind == std::end(kKinds)) {
    return Error{"unknown fault '" + std::string(parts[0]) +
                 "' (estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, "
                 "brake_open:JOINT, extra_load:JOINT:NM, tracker_lost)"};
  }
  FaultSpec spec;
  spec.kind = kind->kind;
  spec.time_s = *time;
  const std::size_t wanted = kind->kind == FaultKind::ExtraLoad ? 3 : kind->joint == 0 ? 1 : 2;
  const bool optional = kind->joint == 1 && parts.size() == 1;
  if (parts.size() != wanted && !optional) {
    const std::string form = kind->kind == FaultKind::ExtraLoad ? "extra_load:JOINT:NM"
                             : kind->joint == 2                 ? std::string(kind->name) + ":JOINT"
                             : kind->joint == 1                 ? std::string(kind->name) + "[:JOINT]"
                                                                : std::string(kind->name);
    return Error{"fault '" + whole + "' must be " + form + "@T"};
  }
  if (parts.size() >= 2) {
    auto joint = jointNamed(parts[1]);
    if (!joint) {
      return Error{"fault '" + whole + "': " + joint.error()};
    }
    spec.joint = *joint;
  }
  if (kind->kind == FaultKind::ExtraLoad) {
    auto torque = finiteNumber(parts[2], "the torque");
    if (!torque) {
      return Error{"fault '" + whole + "': " + torque.error() + " (Nm)"};
    }
    spec.torque_Nm = *torque;
  }
  return spec;
}

bool endangersUser(FaultKind kind) {
  return kind != FaultKind::TrackerLost && kind != FaultKind::ExtraLoad;
}

FaultSchedule::FaultSchedule(std::vector<FaultSpec> faults, FaultDrill* drill, EmergencyStop& emergencyStop,
                             std::size_t capacity)
    : faults_(std::move(faults)), drill_(drill), emergencyStop_(emergencyStop) {
  std::stable_sort(faults_.begin(), faults_.end(),
                   [](const FaultSpec& a, const FaultSpec& b) { return a.time_s < b.time_s; });
  faults_.reserve(std::max(capacity, faults_.size()));
}

bool FaultSchedule::add(const FaultSpec& fault) noexcept {
  if (faults_.size() == faults_.capacity()) {
    return false;  // inserting would allocate
  }
  const auto at =
      std::upper_bound(faults_.begin() + static_cast<std::ptrdiff_t>(next_), faults_.end(), fault,
                       [](const FaultSpec& a, const FaultSpec& b) { return a.time_s < b.time_s; });
  faults_.insert(at, fault);
  return true;
}

std::size_t FaultSchedule::apply(double now_s, FaultSpec* last) noexcept {
  std::size_t injected = 0;
  // The tick clock is a multiple of 0.04 s summed up: a fault at T = 2.0 belongs to the tick at 2.0.
  for (; next_ < faults_.size() && faults_[next_].time_s <= now_s + 1e-9; ++next_, ++injected) {
    const FaultSpec& f = faults_[next_];
    if (f.kind == FaultKind::EStop) {
      emergencyStop_.raise(EStopSource::Button);
    } else if (drill_) {
      drill_->inject(f);
    }
    if (last) {
      *last = f;
    }
  }
  return injected;
}

void FaultSchedule::clear() noexcept {
  if (drill_) {
    drill_->clearFaults();
  }
  faults_.clear();  // keeps the capacity
  next_ = 0;
}

}  // namespace reachstim::bedside
