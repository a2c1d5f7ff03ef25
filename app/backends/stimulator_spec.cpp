#include "app/backends/stimulator_spec.h"

#include "devices/sciencemode1/rehastim1_stimulator.h"

#include <memory>
#include <utility>

namespace reachstim::backends {

namespace {

std::string knownList() {
  std::string known;
  for (const auto& k : knownStimulators()) {
    known += (known.empty() ? "" : ", ") + k;
  }
  return "known: " + known + "; not implemented yet: rehastim2:PORT, rehamove3:PORT";
}

}  // namespace

std::vector<std::string> knownStimulators() {
  return {"rehastim1:PORT"};
}

Result<StimulatorSpec> parseStimulatorSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  StimulatorSpec parsed;
  parsed.kind = spec.substr(0, colon);
  parsed.port = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  if (parsed.kind == "rehastim2" || parsed.kind == "rehamove3") {
    return Error{"stimulator '" + spec + "': " + parsed.kind + " is not implemented yet (" + knownList() +
                 ")"};
  }
  if (parsed.kind != "rehastim1") {
    return Error{"unknown stimulator '" + spec + "' (" + knownList() + ")"};
  }
  if (parsed.port.empty()) {
    return Error{"stimulator '" + spec + "' names no serial port (e.g. rehastim1:/dev/ttyUSB0)"};
  }
  return parsed;
}

Result<bedside::Backends> withStimulator(bedside::Backends backends, const std::string& spec) {
  auto parsed = parseStimulatorSpec(spec);
  if (!parsed) {
    return Error{parsed.error()};
  }
  sciencemode1::Rehastim1Options options;
  options.port = parsed->port;
  auto opened = sciencemode1::Rehastim1Stimulator::open(options);
  if (!opened) {
    return Error{opened.error()};
  }
  sciencemode1::Rehastim1Stimulator* device = opened.value().get();
  std::shared_ptr<Stimulator> stimulator = std::move(opened.value());
  // The stimulator goes first when the bundle goes (it sends Stop); then the rest of the devices.
  auto owner = std::make_shared<std::pair<std::shared_ptr<void>, std::shared_ptr<Stimulator>>>(
      std::move(backends.owner), stimulator);
  backends.stimulator = stimulator.get();
  backends.cues = nullptr;
  backends.reporters[static_cast<std::size_t>(bedside::DeviceRole::Stimulator)] = [device,
                                                                                   port = parsed->port] {
    return bedside::DeviceReport{"RehaStim 1", port, device->connected(), device->description()};
  };
  backends.description += ", " + stimulator->description();
  backends.owner = std::move(owner);
  return backends;
}

}  // namespace reachstim::backends
