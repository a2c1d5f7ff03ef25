#pragma once
// The therapist's hands placing the arm in the exoskeleton (set-up: "move the arm there"). On the virtual
// patient they are simulated; with hardware the therapist moves the arm and this capability is absent.

#include "engine/common/arm.h"

namespace reachstim {

class ArmGuide {
 public:
  virtual ~ArmGuide() = default;
  ArmGuide() = default;
  ArmGuide(const ArmGuide&) = delete;
  ArmGuide& operator=(const ArmGuide&) = delete;

  // Tick thread only; real-time safe. Starts guiding the arm towards `pose` (rad) at `speed_rad_s`; the
  // brakes must be released for the arm to follow.
  virtual void guideTo(const JointArray& pose, double speed_rad_s) = 0;
  // Tick thread only; real-time safe. Whether the arm has arrived and come to rest.
  virtual bool guideSettled() const = 0;
  // Tick thread only; real-time safe. The hands let go (the brakes hold the arm from now on).
  virtual void releaseGuide() = 0;
};

}  // namespace reachstim
