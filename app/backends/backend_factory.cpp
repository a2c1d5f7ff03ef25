#include "app/backends/backend_factory.h"

#include "app/backends/exoskeleton_spec.h"
#include "app/backends/simulated_backends.h"
#include "app/backends/stimulator_spec.h"
#include "app/backends/tracker_spec.h"

#include <memory>

namespace reachstim::backends {

bedside::Backends simulatedBackends(sim::VirtualPatient& patient) {
  bedside::Backends b;
  b.stimulator = &patient;
  b.exoskeleton = &patient;
  b.tracker = &patient;
  b.clock = &patient;
  b.hands = &patient;
  b.cues = &patient;
  b.objects = &patient;
  b.faults = &patient;
  b.session_day = &patient;
  b.description = patient.description();
  for (auto& reporter : b.reporters) {
    reporter = [description = b.description] {
      return bedside::DeviceReport{"virtual patient", "", true, description};
    };
  }
  return b;
}

std::vector<std::string> knownBackends() {
  return {"sim", "hardware"};
}

namespace {

// Hardware without --tracker: a tracker that never sees the hand, so every tracker cell of the reports
// stays empty (not zero) and no position is taken from it.
class AbsentTracker final : public HandTracker {
 public:
  TrackerSample latest() override { return TrackerSample{}; }
};

// Only the devices the specs name: no clock (the world keeps its own time), no hands, no cues, no
// objects, and a tracker only when --tracker names a camera (tracker_spec.h, applied by makeBackends).
Result<bedside::Backends> makeHardware(const BackendOptions& options) {
  if (options.stimulator.empty() || options.exoskeleton.empty()) {
    return Error{"the hardware backend needs --stimulator SPEC and --exoskeleton SPEC"};
  }
  auto tracker = std::make_shared<AbsentTracker>();
  bedside::Backends b;
  b.tracker = tracker.get();
  b.owner = tracker;
  b.description = options.tracker.empty() ? "hardware (no tracker)" : "hardware";
  auto withExo = withExoskeleton(b, options.exoskeleton);
  if (!withExo) {
    return withExo;
  }
  return withStimulator(std::move(withExo.value()), options.stimulator);
}

Result<bedside::Backends> makeSimulated(const BackendOptions& options) {
  auto subject = sim::subjectPreset(options.subject);
  if (!subject) {
    return Error{subject.error()};
  }
  sim::SubjectParams params = *subject;
  params.seed = options.seed;
  auto created = sim::VirtualPatient::create(params);
  if (!created) {
    return Error{"the virtual patient could not be created: " + created.error()};
  }
  std::shared_ptr<sim::VirtualPatient> patient = std::move(created.value());
  bedside::Backends b = simulatedBackends(*patient);
  b.owner = patient;
  return b;
}

// The backend's devices, with the stimulator and exoskeleton its specs name.
Result<bedside::Backends> makeDevices(const BackendOptions& options) {
  if (options.backend == "sim") {
    auto simulated = withExoskeleton(makeSimulated(options), options.exoskeleton);
    if (!simulated || options.stimulator.empty()) {
      return simulated;
    }
    return withStimulator(std::move(simulated.value()), options.stimulator);
  }
  if (options.backend == "hardware") {
    return makeHardware(options);
  }
  std::string known;
  for (const auto& name : knownBackends()) {
    known += (known.empty() ? "" : ", ") + name;
  }
  return Error{"unknown backend '" + options.backend + "' (known: " + known + ")"};
}

}  // namespace

Result<bedside::Backends> makeBackends(const BackendOptions& options) {
  return withTracker(makeDevices(options), options.tracker);
}

}  // namespace reachstim::backends
