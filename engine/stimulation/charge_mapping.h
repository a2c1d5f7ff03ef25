#pragma once
// Pulse charge <-> (pulse width, current amplitude) for the current-controlled stimulator
// (Klauer et al. 2014, section 2.3): "a given charge is equally distributed to pulse width and current
// amplitude (normalized to their maximal values)":
//   pw = sqrt(v pw_max / I_max),  I = sqrt(v I_max / pw_max),  0 <= v <= I_max pw_max.
// Both normalised values pw / pw_max and I / I_max are then equal to sqrt(v / v_max).
// Units: charge in uC (= uA s); 1 mA * 1 us = 1 nC = 0.001 uC.

namespace reachstim::stimulation {

inline constexpr double kPulseWidthMax_us = 500.0;  // paper 2.3: pw_max = 500 us
inline constexpr double kCurrentMax_mA = 127.0;     // paper 2.3: I_max = 127 mA

struct PulseParams {
  double pulse_width_us = 0.0;
  double current_mA = 0.0;
};

// I_max * pw_max = 63.5 uC. Any thread; real-time safe.
double maxCharge_uC();

// The paper's equal split of a charge. Input is clamped to [0, maxCharge_uC()]; NaN gives 0 (no
// stimulation). Any thread; real-time safe.
PulseParams chargeToPulse(double charge_uC);

// The charge of a pulse, pw * I, in uC (the inverse of chargeToPulse; not clamped to the maximum).
// Negative or NaN parts count as 0.
// Any thread; real-time safe.
double pulseToCharge(const PulseParams& pulse);

}  // namespace reachstim::stimulation
