// The ScienceMode 1 encoder against any charges and limits, and the acknowledgement decoder against any
// byte. Properties: a charge above its limit (or the device's 63.5 uC) is refused; an accepted pulse is
// within the device's ranges and never delivers more than was asked; every accepted update encodes; only
// the one exact acknowledgement byte of a command is positive.
#include "devices/sciencemode1/sm1_protocol.h"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>

using namespace reachstim::sciencemode1;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::array<ChannelPulse, 4> pulses{};
  std::size_t channel = 0;
  while (size >= 2 * sizeof(double)) {
    double charge = 0.0;
    double limit = 0.0;
    std::memcpy(&charge, data, sizeof charge);
    std::memcpy(&limit, data + sizeof charge, sizeof limit);
    data += 2 * sizeof(double);
    size -= 2 * sizeof(double);
    auto pulse = pulseForCharge(charge, limit);
    if (!pulse) {
      continue;
    }
    const double delivered_uC = pulse->pulse_width_us * pulse->current_mA * 1e-3;
    if (!(charge <= limit) || charge > 63.5 || delivered_uC > charge + 1e-9 ||
        pulseProblem(*pulse)[0] != '\0') {
      std::abort();
    }
    pulses[channel++ % pulses.size()] = *pulse;
  }
  if (!encodeUpdate(pulses)) {
    std::abort();
  }
  for (std::size_t i = 0; i < size; ++i) {
    int positive = 0;
    for (Command c : {Command::Init, Command::Update, Command::Stop, Command::SinglePulse}) {
      positive += decodeAck(data[i], c) == Ack::Positive ? 1 : 0;
    }
    if (positive > 1) {
      std::abort();  // one byte acknowledges at most one kind of command
    }
  }
  return 0;
}
