#pragma once
// A commanded charge as a pulse a stimulator can deliver: the paper 2.3 equal split (charge_mapping.h),
// after checking the charge against the calibrated maximum and the device limit, rounded DOWN to the
// device's steps so the device never delivers more than commanded. One function for every backend; each
// passes its own steps (SCIENCEMODE.md 5.6, 7.5).
//
// Threads: any; pure. Allocates only for an error message.

#include "engine/common/result.h"
#include "engine/stimulation/charge_mapping.h"

namespace reachstim::stimulation {

struct DeviceSteps {
  double pulse_width_min_us = 20.0;  // shorter pulses are sent as no pulse
  double pulse_width_step_us = 1.0;
  double current_step_mA = 2.0;
  double current_max_mA = 126.0;      // the split's current is rounded down to at most this
  double pulse_width_max_us = 500.0;  // and its pulse width cut to at most this
};

// Refused: NaN charge or limit, a negative charge, a charge above `max_charge_uC` or above
// maxCharge_uC(). A charge too small for the shortest pulse or the smallest current step is no pulse
// (both fields 0).
Result<PulseParams> devicePulseForCharge(double charge_uC, double max_charge_uC, const DeviceSteps& steps);

}  // namespace reachstim::stimulation
