#include "app/backends/stimulator_spec.h"

#include "app/backends/adopt_device.h"
#include "devices/sciencemode1/rehastim1_stimulator.h"
#include "devices/sciencemode2/rehastim2_stimulator.h"
#include "devices/sciencemode4/rehamove3_stimulator.h"

#include <algorithm>
#include <memory>
#include <utility>

namespace reachstim::backends {

namespace {

std::string knownList() {
  std::string known;
  for (const auto& k : knownStimulators()) {
    known += (known.empty() ? "" : ", ") + k;
  }
  return "known: " + known;
}

// Opens one backend with its own options type: the timeouts given replace the device's defaults.
template <typename Backend, typename Options>
Result<std::shared_ptr<Stimulator>> openBackend(Options options, const std::string& port,
                                                const StimulatorOpenOptions& open) {
  options.port = port;
  if (open.ack_timeout_ms > 0) {
    options.ack_timeout_ms = open.ack_timeout_ms;
    options.init_timeout_ms = std::max(options.init_timeout_ms, open.ack_timeout_ms);
  }
  auto opened = Backend::open(options);
  if (!opened) {
    return Error{opened.error()};
  }
  return std::shared_ptr<Stimulator>(std::move(opened.value()));
}

// What the therapist calls the device of a spec kind.
std::string deviceName(const std::string& kind) {
  return kind == "rehastim2" ? "RehaStim 2" : kind == "rehamove3" ? "RehaMove 3" : "RehaStim 1";
}

}  // namespace

std::vector<std::string> knownStimulators() {
  return {"rehastim1:PORT", "rehastim2:PORT", "rehamove3:PORT"};
}

Result<StimulatorSpec> parseStimulatorSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  StimulatorSpec parsed;
  parsed.kind = spec.substr(0, colon);
  parsed.port = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  if (parsed.kind != "rehastim1" && parsed.kind != "rehastim2" && parsed.kind != "rehamove3") {
    return Error{"unknown stimulator '" + spec + "' (" + knownList() + ")"};
  }
  if (parsed.port.empty()) {
    return Error{"stimulator '" + spec + "' names no serial port (e.g. " + parsed.kind + ":/dev/ttyUSB0)"};
  }
  return parsed;
}

Result<std::shared_ptr<Stimulator>> openStimulator(const std::string& spec,
                                                   const StimulatorOpenOptions& open) {
  auto parsed = parseStimulatorSpec(spec);
  if (!parsed) {
    return Error{parsed.error()};
  }
  if (open.ack_timeout_ms < 0) {
    return Error{"stimulator '" + spec + "': the acknowledgement timeout must not be negative"};
  }
  if (parsed->kind == "rehastim2") {
    return openBackend<sciencemode2::Rehastim2Stimulator>(sciencemode2::Rehastim2Options{}, parsed->port,
                                                          open);
  }
  if (parsed->kind == "rehamove3") {
    return openBackend<sciencemode4::Rehamove3Stimulator>(sciencemode4::Rehamove3Options{}, parsed->port,
                                                          open);
  }
  return openBackend<sciencemode1::Rehastim1Stimulator>(sciencemode1::Rehastim1Options{}, parsed->port, open);
}

Result<bedside::Backends> withStimulator(bedside::Backends backends, const std::string& spec) {
  auto parsed = parseStimulatorSpec(spec);
  auto opened = openStimulator(spec);
  if (!opened) {
    return Error{opened.error()};
  }
  Stimulator* stimulator = adoptDevice(backends, std::move(opened.value()));
  backends.stimulator = stimulator;
  backends.cues = nullptr;
  const Stimulator* device = stimulator;
  backends.reporters[static_cast<std::size_t>(bedside::DeviceRole::Stimulator)] =
      [device, name = deviceName(parsed->kind), port = parsed->port] {
        return bedside::DeviceReport{name, port, device->connected(), device->description()};
      };
  backends.description += ", " + stimulator->description();
  return backends;
}

}  // namespace reachstim::backends
