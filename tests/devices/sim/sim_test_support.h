#pragma once
// Small helpers shared by the virtual-patient tests: build a patient, run ticks at 25 Hz.

#include "devices/sim/virtual_patient.h"

#include <QtTest>

#include <cmath>
#include <memory>

namespace reachstim::sim::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A patient for `subject`, or a failed QVERIFY in the caller (returns nullptr).
inline std::unique_ptr<VirtualPatient> makePatient(const SubjectParams& subject,
                                                   const VirtualPatientOptions& options = {}) {
  auto created = VirtualPatient::create(subject, options);
  if (!created.ok()) {
    qWarning("%s", created.error().c_str());
    return nullptr;
  }
  return std::move(created.value());
}

inline SubjectParams preset(const char* name) {
  return subjectPreset(name).value();
}

// Sends `charge` every 40 ms tick for `seconds` of virtual time.
inline void runTicks(VirtualPatient& vp, const MuscleArray& charge, double seconds) {
  const int ticks = static_cast<int>(std::lround(seconds / kSamplePeriod));
  for (int k = 0; k < ticks; ++k) {
    vp.send(charge);
    vp.advance(kSamplePeriod);
  }
}

inline MuscleArray only(Muscle m, double charge_uC) {
  MuscleArray c{};
  c[index(m)] = charge_uC;
  return c;
}

}  // namespace reachstim::sim::test
