#pragma once
// Where the therapist places the arm before ramping a muscle, and the sign of the motion it shows: the
// medial deltoid lifts the hanging arm; the horizontal rotators need the arm raised (a hanging arm shows no
// horizontal rotation); the biceps lifts the forearm from near-straight. The same poses for the headless
// set-up and the GUI wizard. Any thread.

#include "engine/common/arm.h"

namespace reachstim::bedside {

JointArray thresholdPose(Muscle m);
double motionDirection(Muscle m);  // +1: the muscle increases its joint's angle (paper Table 1)

}  // namespace reachstim::bedside
