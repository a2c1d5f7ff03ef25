#include "engine/stimulation/charge_mapping.h"

#include <algorithm>
#include <cmath>

namespace reachstim::stimulation {

namespace {
constexpr double kNanoPerMicro = 1000.0;  // mA * us gives nC; the engine speaks uC
}  // namespace

double maxCharge_uC() {
  return kCurrentMax_mA * kPulseWidthMax_us / kNanoPerMicro;
}

PulseParams chargeToPulse(double charge_uC) {
  // NaN fails every comparison, so test for it first: NaN must never reach the stimulator.
  const double v_uC = std::isnan(charge_uC) ? 0.0 : std::clamp(charge_uC, 0.0, maxCharge_uC());
  const double v_nC = v_uC * kNanoPerMicro;
  return PulseParams{std::sqrt(v_nC * kPulseWidthMax_us / kCurrentMax_mA),
                     std::sqrt(v_nC * kCurrentMax_mA / kPulseWidthMax_us)};
}

double pulseToCharge(const PulseParams& pulse) {
  const auto nonNegative = [](double x) { return x > 0.0 ? x : 0.0; };  // NaN -> 0 as well
  return nonNegative(pulse.pulse_width_us) * nonNegative(pulse.current_mA) / kNanoPerMicro;
}

}  // namespace reachstim::stimulation
