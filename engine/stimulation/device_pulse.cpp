#include "engine/stimulation/device_pulse.h"

#include "engine/common/c_format.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace reachstim::stimulation {

namespace {

// Short and locale-independent: "20.1", "63.5".
std::string toText(double x) {
  return formatC("%g", x);
}

double floorTo(double x, double step) {
  return std::floor(x / step) * step;
}

}  // namespace

Result<PulseParams> devicePulseForCharge(double charge_uC, double max_charge_uC, const DeviceSteps& steps) {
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
  PulseParams pulse;
  pulse.pulse_width_us =
      std::min(steps.pulse_width_max_us, floorTo(split.pulse_width_us, steps.pulse_width_step_us));
  pulse.current_mA = std::min(floorTo(steps.current_max_mA, steps.current_step_mA),
                              floorTo(split.current_mA, steps.current_step_mA));
  if (pulse.pulse_width_us < steps.pulse_width_min_us || pulse.current_mA <= 0.0) {
    return PulseParams{};
  }
  return pulse;
}

}  // namespace reachstim::stimulation
