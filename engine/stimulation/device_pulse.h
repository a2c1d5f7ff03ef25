#pragma once
// A charge as a stimulator can deliver it: the paper 2.3 equal split (charge_mapping.h) rounded DOWN to
// the device's steps, so the device never delivers more than commanded, after the checks every
// stimulator backend must make before encoding (docs/SCIENCEMODE.md 4.2). Shared by the ScienceMode
// backends, each with its own device ranges.
//
// Threads: any; pure. Allocates only when it returns an error.

#include "engine/common/result.h"

namespace reachstim::stimulation {

// What a device delivers: pulse widths 0 or pulse_width_min_us..pulse_width_max_us in 1 us steps,
// currents 0..current_max_mA in current_step_mA steps.
struct DeviceSteps {
  int pulse_width_min_us = 20;
  int pulse_width_max_us = 500;
  int current_step_mA = 2;
  int current_max_mA = 126;
};

struct DevicePulse {
  int pulse_width_us = 0;
  int current_mA = 0;
};

// Refused: NaN charge or limit, a negative charge, a charge above `max_charge_uC` (the calibrated
// maximum) or above the paper's 63.5 uC. A charge too small for the device's shortest pulse (or its
// smallest current step) is no pulse.
Result<DevicePulse> devicePulseForCharge(double charge_uC, double max_charge_uC, const DeviceSteps& steps);

}  // namespace reachstim::stimulation
