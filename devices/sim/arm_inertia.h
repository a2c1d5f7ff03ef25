#pragma once
// Segment masses, centres of mass and inertias of the arm plus exoskeleton shells, scaled from body
// mass and height, and the gravity torques they cause. Closed forms so the spring, the elastic band
// and the tracker's deflection model can use them without asking MuJoCo.

#include "devices/sim/subject.h"

namespace reachstim::sim {

struct SegmentInertia {
  double mass_kg = 0.0;
  double com_m = 0.0;               // distance from the proximal joint along the segment axis
  double inertia_transverse = 0.0;  // kg m^2 about the centre of mass, perpendicular to the axis
  double inertia_axial = 0.0;       // kg m^2 about the segment axis
};

struct ArmInertia {
  SegmentInertia upper_human, fore_human;  // the person's arm only (what sags in the straps)
  SegmentInertia upper, fore;              // person + exoskeleton shell (what MuJoCo moves)
};

// Winter (2009) Table 4.1 fractions (VIRTUAL_PATIENT.md 2.1), female masses scaled by de Leva's F/M
// ratios, plus the exoskeleton shells as point-like rods. Any thread; real-time safe.
ArmInertia armInertia(const SubjectParams& subject);

// Generalised gravity torques (Nm, per Joint) of the given segments at angles q, for segments whose
// centres of mass lie on the axes of equation (1). Any thread; real-time safe.
JointArray gravityTorque(const SegmentInertia& upper, const SegmentInertia& fore,
                         const SubjectParams& subject, const JointArray& q);

}  // namespace reachstim::sim
