#pragma once
// One task trial on the virtual patient under a virtual clock, with the user's answers simulated: START
// and confirmations are given after a short dwell (the time a gaze selection takes), hand actions after
// the time a hand needs to open or close. The ArmSystem tick runs exactly as it does in real time.
// Calling thread only; allocates.

#include "app/session/arm_system.h"
#include "app/session/setup_result.h"
#include "devices/sim/virtual_patient.h"
#include "engine/session/trial_record.h"
#include "engine/tasks/task_definition.h"

namespace reachstim::session {

// Sees a trial start and end, e.g. to record it into the database while it runs. Calling thread.
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  // The system is loaded and about to run; an error stops the trial before it starts.
  virtual Result<bool> started(ArmSystem& system, const TrialRecord& header) = 0;
  // The runner has stopped; `record` is complete.
  virtual Result<bool> finished(const TrialRecord& record) = 0;
};

struct SimulatedTrialOptions {
  std::string subject = "S1";
  int trial = 1;
  bool slip_correction = true;
  double answer_dwell_s = 1.0;  // gaze dwell + confirmation
  double hand_action_s = 1.5;   // the user opens or closes the hand
  double max_trial_s = 600.0;   // a trial that has not ended by then is aborted
  std::uint64_t seed = 1;       // where the objects stand on the table
  bool realtime = false;        // 25 Hz wall clock through the RealtimeRunner instead of the virtual clock
  TrialObserver* observer = nullptr;  // with an observer the tick also fills the recorder's queues
};

// The global-frame positions of the task's objects as the calibrated tracker reports them, from where the
// objects really are (the virtual patient's camera sees them with its noise). Allocates.
tasks::TaskContext taskContextFor(const sim::VirtualPatient& patient, const SetupResult& setup,
                                  const tasks::TaskDefinition& task, std::uint64_t seed);

ArmSystemSetup armSystemSetup(const SetupResult& setup, bool slipCorrection);

// Runs the task once; `intensities` carries the controllers' stored intensities into the next trial.
Result<TrialRecord> runSimulatedTrial(sim::VirtualPatient& patient, const SetupResult& setup,
                                      const tasks::TaskDefinition& task, const SimulatedTrialOptions& options,
                                      std::array<double, 2>& intensities);

}  // namespace reachstim::session
