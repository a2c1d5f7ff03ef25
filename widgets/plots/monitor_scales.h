#pragma once
// How the monitor draws its numbers (plain C++, no Qt): angles in degrees, each muscle's charge as a
// fraction of its calibrated range as in the paper's Figure 9 (medial deltoid over [threshold, max], the
// other muscles over [0, max]), brake states as one step row per joint.

#include "engine/common/arm.h"
#include "engine/common/stimulation_calibration.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace reachstim::plots {

// Any thread; real-time safe.
constexpr double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

// The lower end of a muscle's plotted range: the medial deltoid works above its threshold (paper
// section 2.5.2), the others from zero. Any thread; real-time safe.
inline double chargeRangeLow(const StimulationCalibration& c, Muscle m) {
  return m == Muscle::DeltoidMedial ? muscle(c, m).threshold_uC : 0.0;
}

// charge_uC as a fraction of the muscle's range: 0 at the lower end, 1 at the calibrated maximum, beyond
// 1 when the maximum is exceeded (so it shows). NaN (not drawn) while the range is empty, i.e. before
// calibration. Any thread; real-time safe.
inline double chargeFraction(const StimulationCalibration& c, Muscle m, double charge_uC) {
  const double low = chargeRangeLow(c, m);
  const double span = muscle(c, m).max_uC - low;
  if (!(span > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (charge_uC - low) / span;
}

// Brake rows, top to bottom theta_u, phi_u, theta_f: each row is kBrakeRowHeight tall, released at its
// base and locked one unit higher. Any thread; real-time safe.
inline constexpr double kBrakeRowHeight = 1.5;
constexpr double brakeRowBase(Joint j) {
  return (kJointCount - 1 - index(j)) * kBrakeRowHeight;
}
constexpr double brakeLevel(Joint j, bool locked) {
  return brakeRowBase(j) + (locked ? 1.0 : 0.0);
}

}  // namespace reachstim::plots
