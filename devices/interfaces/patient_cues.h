#pragma once
// What the therapist sees and hears of the patient during the threshold search (paper 2.3): how strongly
// the ramped muscle contracts under the skin, and at which charge the patient says "that's enough". On
// the virtual patient these come from its muscle model and tolerance; at a real bedside the therapist
// watches and listens, and this capability is absent.

#include "engine/common/arm.h"

namespace reachstim {

class PatientCues {
 public:
  virtual ~PatientCues() = default;
  PatientCues() = default;
  PatientCues(const PatientCues&) = delete;
  PatientCues& operator=(const PatientCues&) = delete;

  // Tick thread only; real-time safe. Fraction 0..1 of the muscle's fibres contracting now.
  virtual double activation(Muscle m) const = 0;
  // Any thread; real-time safe. The largest charge (uC) the patient accepts on this muscle.
  virtual double toleratedCharge_uC(Muscle m) const = 0;
};

}  // namespace reachstim
