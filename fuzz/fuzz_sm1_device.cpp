// What the emulator's RehaStim 1 (and the tests' fake) receives from a host: any bytes, in any pieces.
// Properties: every command is answered with the acknowledgement byte of its own kind; the device's
// output never exceeds the protocol's ranges; how the bytes were split changes nothing.
#include "devices/sciencemode1/sm1_device.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

using namespace reachstim::sciencemode1;

namespace {

struct Run {
  std::vector<std::uint8_t> acks;
  std::array<ChannelPulse, kDeviceChannels> output{};
};

Run serve(std::span<const std::uint8_t> bytes, std::size_t split) {
  Sm1Device device;
  Run run;
  const auto answer = [&](const Sm1Device::Received& r) {
    if ((r.ack >> 6) != (r.bytes.empty() ? 0 : (r.bytes[0] >> 5) & 3)) {
      std::abort();  // an acknowledgement names the command it answers (SCIENCEMODE.md 5.5)
    }
    run.acks.push_back(r.ack);
  };
  device.receive(bytes.first(split), answer);
  device.receive(bytes.subspan(split), answer);
  run.output = device.output();
  for (const ChannelPulse& p : run.output) {
    if (p.pulse_width_us < 0 || p.pulse_width_us > 500 || p.current_mA < 0 || p.current_mA > 127) {
      std::abort();
    }
  }
  return run;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  const std::size_t split = bytes.empty() ? 0 : data[0] % (bytes.size() + 1);
  const Run whole = serve(bytes, bytes.size());
  const Run pieces = serve(bytes, split);
  if (whole.acks != pieces.acks) {
    std::abort();
  }
  for (std::size_t c = 0; c < whole.output.size(); ++c) {
    if (whole.output[c].pulse_width_us != pieces.output[c].pulse_width_us ||
        whole.output[c].current_mA != pieces.output[c].current_mA) {
      std::abort();
    }
  }
  return 0;
}
