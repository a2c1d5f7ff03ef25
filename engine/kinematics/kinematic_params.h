#pragma once
// The nine calibrated parameters of Klauer et al. 2014, section 2.4.1: the arm geometry of equation (1)
// and the tracker-to-global transformation of equation (3).

#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/tracker_transform.h"

namespace reachstim {

struct KinematicParams {
  ArmGeometry arm;
  TrackerTransform tracker;
};

}  // namespace reachstim
