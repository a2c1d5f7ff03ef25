#pragma once
// Faults a therapist can rehearse on the virtual patient (a "fault drill": `reachstim-cli trial --fault`,
// docs/SAFETY.md "Faults from the command line"). Only a simulation can break itself on request; hardware
// has no such capability. The emergency-stop button is not a device fault: the trial raises its own
// EmergencyStop for FaultKind::EStop and never passes it here.

#include "engine/common/arm.h"

namespace reachstim {

enum class FaultKind : std::uint8_t {
  EStop,          // the emergency-stop button pressed
  EncoderFreeze,  // the encoders keep reporting their last reading
  EncoderNan,     // one joint's encoder reports NaN
  EncoderJump,    // one joint's encoder reading jumps by kEncoderJumpRad
  StimNoAck,      // the stimulator stops acknowledging and keeps its last charges
  StimUnplugged,  // the stimulator is gone: no acknowledgement ever again and no output
  BrakeOpen,      // one joint's brake fails open (holds nothing)
  ExtraLoad,      // an extra torque on one joint (a cup, a push)
  TrackerLost,    // the camera no longer sees the marker
};

inline constexpr double kEncoderJumpRad = 20.0 * 3.14159265358979323846 / 180.0;

struct FaultSpec {
  FaultKind kind = FaultKind::EStop;
  Joint joint = Joint::ShoulderElevation;  // EncoderNan, EncoderJump, BrakeOpen, ExtraLoad
  double torque_Nm = 0.0;                  // ExtraLoad
  double time_s = 0.0;                     // on the task clock (timeseries.csv time_s)
};

class FaultDrill {
 public:
  virtual ~FaultDrill() = default;
  FaultDrill() = default;
  FaultDrill(const FaultDrill&) = delete;
  FaultDrill& operator=(const FaultDrill&) = delete;

  // Tick thread only; real-time safe. The fault holds from the next device call on, added to any already
  // injected (spec.time_s is the caller's schedule and is ignored here).
  virtual void inject(const FaultSpec& spec) = 0;
  // Tick thread only; real-time safe. Every injected fault repaired (the drill is over).
  virtual void clearFaults() = 0;
};

}  // namespace reachstim
