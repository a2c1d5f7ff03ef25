#pragma once
// One task trial without a screen, with the user's answers simulated: START and confirmations are given
// after a short dwell (the time a gaze selection takes), hand actions after the time a hand needs to open
// or close. The devices are any Backends bundle: the virtual patient under its virtual clock (or at 25 Hz
// wall clock with `realtime`), or hardware (no clock: always on the wall clock through the real-time
// runner). The ArmSystem tick runs exactly as it does in real time. Calling thread only; allocates.

#include "app/bedside/arm_system.h"
#include "app/bedside/backends.h"
#include "app/bedside/fault_schedule.h"
#include "app/bedside/setup_result.h"
#include "app/bedside/trial_commander.h"
#include "engine/motion/motion_config.h"
#include "engine/tasks/task_definition.h"
#include "engine/trials/trial_record.h"

#include <map>
#include <string>

namespace reachstim::bedside {

// Sees a trial start and end, e.g. to record it into the database while it runs. Calling thread.
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  // The system is loaded and about to run; an error stops the trial before it starts.
  virtual Result<bool> started(ArmSystem& system, const trials::TrialRecord& header) = 0;
  // The runner has stopped; `record` is complete.
  virtual Result<bool> finished(const trials::TrialRecord& record) = 0;
};

struct HeadlessTrialOptions {
  std::string subject = "S1";
  int trial = 1;
  bool slip_correction = true;
  // Beyond the paper: the tracker may correct a movement's final joint targets (tracker_correction.h);
  // only with our controller.
  bool tracker_correction = true;
  motion::Controller controller = motion::Controller::ReachStim;  // --controller paper|reachstim
  double answer_dwell_s = 1.0;                                    // gaze dwell + confirmation
  double hand_action_s = 1.5;                                     // the user opens or closes the hand
  double max_trial_s = 600.0;  // a trial that has not ended by then is aborted
  std::uint64_t seed = 1;      // where the objects stand on the table
  bool realtime = false;       // 25 Hz wall clock through the RealtimeRunner instead of the virtual clock
                               // (implied when the backends have no clock)
  // Where objects stand (global frame, m), taken as given: for a backend without an ObjectLocator, and
  // over what the camera sees otherwise.
  std::map<std::string, Eigen::Vector3d> objects;
  TrialObserver* observer = nullptr;  // with an observer the tick also fills the recorder's queues
  // A drill: each fault injected at the first tick whose task time is >= its time_s, repaired when the
  // trial ends. Needs backends.faults (the virtual patient) unless every fault is an emergency stop.
  std::vector<FaultSpec> faults;
  // Commands from outside while the task runs (the module link). It lives on the wall clock, so a
  // trial with a commander runs through the real-time runner, as `realtime` does.
  TrialCommander* commander = nullptr;
  // Beyond the paper: trial-to-trial learning (engine/motion/movement_learning.h). The table the trial
  // starts from, updated in place with what it taught (and the task it belongs to, also with `learning`
  // false); nullptr: no learning.
  bool learning = true;
  motion::MovementLearning* learned = nullptr;
  // The fatigue watch's baseline (what the session's first repetitions needed), updated in place; nullptr:
  // every trial is its own first time.
  motion::FatigueBaseline* fatigue_baseline = nullptr;
};

// How long a trial that ended in the safe state keeps recording (brakes locked, no charge), so what the
// arm did after the stop is on record.
inline constexpr double kRecordAfterStop_s = 2.0;

// The global-frame positions of the task's objects as the calibrated tracker reports them, from where the
// camera sees them (null `objects`: no object is known); `known` positions are taken as they are and
// override the camera. Allocates.
tasks::TaskContext taskContextFor(const ObjectLocator* objects, const SetupResult& setup,
                                  const tasks::TaskDefinition& task, std::uint64_t seed,
                                  const std::map<std::string, Eigen::Vector3d>& known = {});

// The mover runs `controller`'s constants (engine/motion/motion_config.h); slipCorrection = false turns
// the slip correction off whichever controller runs (the paper's has none). The tracker correction is on
// for our controller only.
ArmSystemSetup armSystemSetup(const SetupResult& setup, bool slipCorrection,
                              motion::Controller controller = motion::Controller::ReachStim);

// Runs the task once; `intensities` carries the controllers' stored intensities into the next trial.
Result<trials::TrialRecord> runHeadlessTrial(const Backends& backends, const SetupResult& setup,
                                             const tasks::TaskDefinition& task,
                                             const HeadlessTrialOptions& options,
                                             std::array<double, 2>& intensities);

}  // namespace reachstim::bedside
