#pragma once
// The devices one bedside session drives, as the session layer sees them: the three devices every
// backend has (stimulator, exoskeleton, hand tracker) and the capabilities only some have. The virtual
// patient offers all of them; hardware offers the devices only (the therapist's own hands place the arm,
// the therapist's own eyes see the contraction, and the world keeps its own time). Made by the one factory
// in app/backends from settings and the command line; nothing in this layer knows which backend it got.
//
// Threads: built and destroyed outside the tick; the devices are then used by the tick thread only.

#include "app/bedside/device_report.h"
#include "devices/interfaces/arm_guide.h"
#include "devices/interfaces/camera_view.h"
#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/fault_drill.h"
#include "devices/interfaces/hand_tracker.h"
#include "devices/interfaces/object_locator.h"
#include "devices/interfaces/patient_cues.h"
#include "devices/interfaces/session_day.h"
#include "devices/interfaces/simulation_clock.h"
#include "devices/interfaces/stimulator.h"

#include <memory>
#include <string>

namespace reachstim::bedside {

struct Backends {
  Stimulator* stimulator = nullptr;
  Exoskeleton* exoskeleton = nullptr;
  HandTracker* tracker = nullptr;
  // Optional capabilities; null when the backend has none.
  SimulationClock* clock = nullptr;   // the loop advances it after every tick
  ArmGuide* hands = nullptr;          // the simulated therapist's hands
  PatientCues* cues = nullptr;        // visible contraction, tolerated charge
  ObjectLocator* objects = nullptr;   // where the camera sees the task's objects
  FaultDrill* faults = nullptr;       // faults on request, for drills (app/bedside/fault_schedule.h)
  SessionDay* session_day = nullptr;  // the patient of a session's date (the virtual patient's)
  CameraView* camera = nullptr;       // the camera's image of the workspace (the gaze screen shows it)
  std::string description;            // for the therapist ("virtual patient S1 (seed 1)")
  DeviceReporters reporters;          // per device, for the status header (device_report.h)
  std::shared_ptr<void> owner;        // keeps the devices alive; empty when the caller owns them

  bool complete() const { return stimulator && exoskeleton && tracker; }
};

}  // namespace reachstim::bedside
