#include "app/backends/gaze_spec.h"

#include <charconv>

namespace reachstim::backends {

namespace {
constexpr std::string_view kPupil = "pupil:tcp://";
}

Result<std::optional<pupil::PupilOptions>> parseGazeSpec(const std::string& spec) {
  if (spec.empty() || spec == "mouse") {
    return std::optional<pupil::PupilOptions>{};
  }
  const std::string usage = "gaze '" + spec + "': expected mouse or pupil:tcp://HOST:PORT[/SURFACE]";
  if (spec.rfind(kPupil, 0) != 0) {
    return Error{usage};
  }
  pupil::PupilOptions options;
  std::string rest = spec.substr(kPupil.size());
  if (const auto slash = rest.find('/'); slash != std::string::npos) {
    options.surface = rest.substr(slash + 1);
    rest.resize(slash);
    if (options.surface.empty() || options.surface.find_first_of("/ \t") != std::string::npos) {
      return Error{"gaze '" + spec + "': the surface name is empty or holds '/' or spaces"};
    }
  }
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    return Error{usage};
  }
  options.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  unsigned value = 0;
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || error != std::errc{} || end != port.data() + port.size() || value == 0 ||
      value > 65535) {
    return Error{"gaze '" + spec + "': the port '" + port + "' is not 1-65535"};
  }
  options.remote_port = static_cast<std::uint16_t>(value);
  return std::optional<pupil::PupilOptions>(options);
}

Result<std::unique_ptr<GazeSource>> makeGazeSource(const std::string& spec) {
  auto parsed = parseGazeSpec(spec);
  if (!parsed) {
    return Error{parsed.error()};
  }
  if (!*parsed) {
    return std::unique_ptr<GazeSource>{};
  }
  auto client = pupil::PupilClient::create(**parsed);
  if (!client) {
    return Error{client.error()};
  }
  return std::unique_ptr<GazeSource>(std::move(client.value()));
}

}  // namespace reachstim::backends
