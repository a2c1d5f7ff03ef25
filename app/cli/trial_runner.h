#pragma once
// What `reachstim-cli trial` and `study` share: one subject on the virtual patient, set up once, then the
// task repeated, with a rest between trials as in a clinical session; or, with hardware, the task on the
// devices from a calibration (runTrials). Progress lines go to stderr.

#include "app/bedside/backends.h"
#include "app/bedside/setup_result.h"
#include "app/cli/command_options.h"
#include "app/link/link_listener.h"
#include "devices/sim/subject.h"
#include "engine/motion/motion_config.h"
#include "engine/setup/pose_calibration_procedure.h"
#include "engine/tasks/task_definition.h"
#include "engine/trials/trial_record.h"

#include <QDate>
#include <QJsonObject>
#include <QString>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace reachstim::cli {

struct TrialRunOptions {
  int repeat = 1;
  std::uint64_t seed = 1;
  bool slip_correction = true;
  bool tracker_correction = true;  // --no-tracker-correction turns it off (our controller only has it)
  motion::Controller controller = motion::Controller::ReachStim;
  // --calibration-poses resting|held: how the set-up's 12 poses carry the arm's weight; unset, the
  // controller's own (resting in the shells for ours, held by the hands for the paper's).
  std::optional<setup::PoseLoading> pose_loading;
  bool learning = true;  // trial-to-trial learning of the start charges (--no-learning turns it off)
  // --reidentify auto: after a trial whose fatigue watch warned, the shoulder's step response is recorded
  // and identified again (the set-up's procedure) and the next trial uses the new controller.
  bool reidentify_auto = false;
  double rest_between_trials_s = 60.0;  // the user rests (brakes locked, no stimulation)
  bool realtime = false;  // trials at 25 Hz wall clock (the set-up still runs on the virtual clock)
  std::optional<bedside::SetupResult> calibration;  // start from an earlier set-up instead of a new one
  QString database;    // record every trial into this SQLite file while it runs (empty: no recording)
  QString patient;     // with database: the run is one stored session of this patient (empty: none)
  QDate session_date;  // that session's date (invalid: today)
  // Object positions (global frame, m) given on the command line; a backend without a camera has no other.
  std::map<std::string, Eigen::Vector3d> objects;
  std::vector<FaultSpec> faults;  // a drill in every trial (--fault KIND@T; the virtual patient only)
  // The module link (--link): commands every trial on the wall clock; its counts go into summary.json.
  link::LinkListener* link = nullptr;
  // --tracker SPEC (app/backends/tracker_spec.h): the camera that sees the hand and the objects during the
  // trials; on the virtual patient its own simulated camera still serves the set-up. Empty: the backend's.
  std::string tracker;
};

struct SubjectRun {
  bedside::SetupResult setup;
  std::vector<trials::TrialRecord> trials;
  int reidentifications = 0;  // --reidentify auto: how often the shoulder was identified again
};

// --controller paper|reachstim, shared by trial and study: declared, then read (an error names the choices).
void addControllerOption(CommandOptions& args);
// --no-tracker-correction (trial, study).
void addTrackerCorrectionFlag(CommandOptions& args);
// --calibration-poses resting|held (trial, study).
void addCalibrationPosesOption(CommandOptions& args);
Result<motion::Controller> controllerOption(const CommandOptions& args);
// The controller choices trial and study share, read into `options`: --controller, --no-slip-correction,
// --no-tracker-correction, --no-learning, --calibration-poses. An error names the bad --controller or
// --calibration-poses.
Result<bool> readControllerChoices(const CommandOptions& args, TrialRunOptions& options);
// How the set-up's calibration poses carry the arm's weight: --calibration-poses, else the controller's own.
setup::PoseLoading poseLoadingOf(const TrialRunOptions& options);
// True when the trial's fatigue watch warned (an event `fatigue_warning`). Any thread.
bool fatigueWarned(const trials::TrialRecord& trial);

Result<SubjectRun> runSubject(const sim::SubjectParams& subject, const tasks::TaskDefinition& task,
                              const TrialRunOptions& options);

// The task repeated on `backends`, which are already set up as `setup` says (hardware, or a virtual
// patient after its set-up); `subject` names the trials. A trial that ends in the safe state is a result,
// not an error.
Result<SubjectRun> runTrials(const bedside::Backends& backends, const std::string& subject,
                             const bedside::SetupResult& setup, const tasks::TaskDefinition& task,
                             const TrialRunOptions& options);

// Writes `object` as indented JSON into the file at `path` (replaced).
Result<bool> writeJson(const QString& path, const QJsonObject& object);

// Writes movements.csv, timeseries.csv, events.csv, calibration.json, poses.csv, step_response.csv and
// summary.json into `dir` (created if needed); the summary object is also returned for stdout. With a
// link the summary gains "link" with its counts (docs/MODULE_LINK.md "Counts").
Result<QJsonObject> writeTrialDirectory(const QString& dir, const SubjectRun& run,
                                        const link::LinkListener* link = nullptr);

}  // namespace reachstim::cli
