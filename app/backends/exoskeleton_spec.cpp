#include "app/backends/exoskeleton_spec.h"

#include "app/backends/adopt_device.h"
#include "devices/exo_board/exoboard_host.h"

#include <charconv>
#include <memory>

namespace reachstim::backends {

namespace {

constexpr std::string_view kExoBoard = "exoboard:";

Result<exoboard::HostOptions> parseExoBoard(const std::string& spec) {
  exoboard::HostOptions options;
  std::string rest = spec.substr(kExoBoard.size());
  if (const auto at = rest.rfind('@'); at != std::string::npos) {
    const std::string baud = rest.substr(at + 1);
    int value = 0;
    const auto [end, error] = std::from_chars(baud.data(), baud.data() + baud.size(), value);
    if (error != std::errc{} || end != baud.data() + baud.size() || value <= 0) {
      return Error{"exoskeleton '" + spec + "': the baud rate '" + baud + "' is not a positive number"};
    }
    options.baud_rate = value;
    rest.resize(at);
  }
  if (rest.empty()) {
    return Error{"exoskeleton '" + spec + "': no serial port (exoboard:PORT, e.g. exoboard:/dev/ttyACM0)"};
  }
  options.port = rest;
  return options;
}

}  // namespace

std::vector<std::string> knownExoskeletonSpecs() {
  return {"exoboard:PORT[@BAUD]"};
}

Result<bedside::Backends> withExoskeleton(Result<bedside::Backends> bundle, const std::string& spec) {
  if (spec.empty() || !bundle) {
    return bundle;
  }
  if (spec.compare(0, kExoBoard.size(), kExoBoard) != 0) {
    std::string known;
    for (const auto& name : knownExoskeletonSpecs()) {
      known += (known.empty() ? "" : ", ") + name;
    }
    return Error{"unknown exoskeleton '" + spec + "' (known: " + known + ")"};
  }
  auto options = parseExoBoard(spec);
  if (!options) {
    return Error{options.error()};
  }
  auto opened = exoboard::ExoBoardHost::open(*options);
  if (!opened) {
    return Error{opened.error()};
  }
  bedside::Backends replaced = bundle.value();
  exoboard::ExoBoardHost* host = adoptDevice(replaced, std::move(opened.value()));
  replaced.exoskeleton = host;
  // The simulated hands would move the virtual arm, which these encoders do not read: the therapist's own
  // hands place the real one (the wizard's "release brakes for placement").
  replaced.hands = nullptr;
  replaced.reporters[static_cast<std::size_t>(bedside::DeviceRole::Exoskeleton)] = [host,
                                                                                    port = options->port] {
    return bedside::DeviceReport{"exoskeleton board", port, host->connected(), host->description()};
  };
  replaced.description += "; exoskeleton: " + host->description();
  return replaced;
}

}  // namespace reachstim::backends
