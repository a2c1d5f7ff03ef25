#include "engine/stimulation/device_pulse.h"

#include "engine/stimulation/charge_mapping.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace reachstim::stimulation {

namespace {

std::string toText(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') {
    s.pop_back();
  }
  return s;
}

}  // namespace

Result<DevicePulse> devicePulseForCharge(double charge_uC, double max_charge_uC, const DeviceSteps& steps) {
  if (std::isnan(charge_uC) || std::isnan(max_charge_uC)) {
    return Error{"charge is not a number"};
  }
  if (charge_uC < 0.0) {
    return Error{"charge " + toText(charge_uC) + " uC is negative"};
  }
  if (charge_uC > max_charge_uC) {
    return Error{"charge " + toText(charge_uC) + " uC is above the calibrated maximum " +
                 toText(max_charge_uC) + " uC"};
  }
  if (charge_uC > maxCharge_uC()) {
    return Error{"charge " + toText(charge_uC) + " uC is above the device limit " + toText(maxCharge_uC()) +
                 " uC"};
  }
  const PulseParams split = chargeToPulse(charge_uC);
  DevicePulse pulse;
  pulse.pulse_width_us =
      std::min(steps.pulse_width_max_us, static_cast<int>(std::floor(split.pulse_width_us)));
  pulse.current_mA =
      std::min(steps.current_max_mA, static_cast<int>(std::floor(split.current_mA / steps.current_step_mA)) *
                                         steps.current_step_mA);
  if (pulse.pulse_width_us < steps.pulse_width_min_us || pulse.current_mA <= 0) {
    return DevicePulse{};
  }
  return pulse;
}

}  // namespace reachstim::stimulation
