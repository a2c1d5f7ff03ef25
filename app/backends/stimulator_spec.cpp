#include "app/backends/stimulator_spec.h"

#include "devices/sciencemode1/rehastim1_stimulator.h"
#include "devices/sciencemode2/rehastim2_stimulator.h"

#include <memory>
#include <utility>

namespace reachstim::backends {

namespace {

std::string knownList() {
  std::string known;
  for (const auto& k : knownStimulators()) {
    known += (known.empty() ? "" : ", ") + k;
  }
  return "known: " + known + "; not implemented yet: rehamove3:PORT";
}

// Opens the backend of a parsed spec; each checks its own line and handshake.
Result<std::unique_ptr<Stimulator>> openStimulator(const StimulatorSpec& spec) {
  if (spec.kind == "rehastim2") {
    sciencemode2::Rehastim2Options options;
    options.port = spec.port;
    auto opened = sciencemode2::Rehastim2Stimulator::open(options);
    if (!opened) {
      return Error{opened.error()};
    }
    return std::unique_ptr<Stimulator>(std::move(opened.value()));
  }
  sciencemode1::Rehastim1Options options;
  options.port = spec.port;
  auto opened = sciencemode1::Rehastim1Stimulator::open(options);
  if (!opened) {
    return Error{opened.error()};
  }
  return std::unique_ptr<Stimulator>(std::move(opened.value()));
}

}  // namespace

std::vector<std::string> knownStimulators() {
  return {"rehastim1:PORT", "rehastim2:PORT"};
}

Result<StimulatorSpec> parseStimulatorSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  StimulatorSpec parsed;
  parsed.kind = spec.substr(0, colon);
  parsed.port = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  if (parsed.kind == "rehamove3") {
    return Error{"stimulator '" + spec + "': " + parsed.kind + " is not implemented yet (" + knownList() +
                 ")"};
  }
  if (parsed.kind != "rehastim1" && parsed.kind != "rehastim2") {
    return Error{"unknown stimulator '" + spec + "' (" + knownList() + ")"};
  }
  if (parsed.port.empty()) {
    return Error{"stimulator '" + spec + "' names no serial port (e.g. " + parsed.kind + ":/dev/ttyUSB0)"};
  }
  return parsed;
}

Result<bedside::Backends> withStimulator(bedside::Backends backends, const std::string& spec) {
  auto parsed = parseStimulatorSpec(spec);
  if (!parsed) {
    return Error{parsed.error()};
  }
  auto opened = openStimulator(*parsed);
  if (!opened) {
    return Error{opened.error()};
  }
  std::shared_ptr<Stimulator> stimulator = std::move(opened.value());
  // The stimulator goes first when the bundle goes (it sends Stop); then the rest of the devices.
  auto owner = std::make_shared<std::pair<std::shared_ptr<void>, std::shared_ptr<Stimulator>>>(
      std::move(backends.owner), stimulator);
  backends.stimulator = stimulator.get();
  backends.cues = nullptr;
  backends.description += ", " + stimulator->description();
  backends.owner = std::move(owner);
  return backends;
}

}  // namespace reachstim::backends
