#pragma once
// Equation (1) of Klauer et al. 2014, the rigid model the engine also uses, plus the true hand
// position the tracker sees: the rigid model evaluated on the arm's actual (sagging) angles from a
// shoulder centre that rises with elevation. The simulator's own copy keeps devices/sim free of
// engine dependencies; tests check it against MuJoCo and the engine's forward kinematics.

#include "devices/sim/arm_inertia.h"
#include "devices/sim/subject.h"

#include <Eigen/Core>

namespace reachstim::sim {

// R(theta, phi) = Rz(phi) Ry(-theta), equation (2). Any thread; real-time safe.
Eigen::Matrix3d armRotation(double theta, double phi);

// p = -(l_u R(tu, pu) + l_f R(tu, pu) R(tf, phi_f)) e_z. Any thread; real-time safe.
Eigen::Vector3d rigidHandPosition(const JointArray& q, double upper_m, double fore_m, double phi_f);

// Where the hand marker really is (global frame) for the exoskeleton's joint angles q: equation (1) plus
// the deflection of DeflectionParams. `muscle_Nm` is the stimulated muscles' torque per joint, which
// pushes the arm inside the shells as the weight does; `weight_share` the share of the arm's weight the
// straps carry (1 in use; 1 - hands_carry_share while the therapist's hands hold the arm).
// Any thread; real-time safe.
Eigen::Vector3d deflectedHandPosition(const SubjectParams& subject, const ArmInertia& inertia,
                                      const JointArray& q, const JointArray& muscle_Nm = {},
                                      double weight_share = 1.0);

}  // namespace reachstim::sim
