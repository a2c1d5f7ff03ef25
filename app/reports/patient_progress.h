#pragma once
// Progress over sessions for one patient: per session, how well and how fast the task went and how much
// stimulation it needed. Qt Core; the figures reuse the trial statistics of the study tables
// (engine/trials/trial_statistics via app/reports/trial_summary), so a session's errors and task time
// are the same numbers summary.json gives for those trials.
//
// Definitions (every figure over the session's *completed* trials only: an aborted trial's partial task
// would read as faster and its unfinished movements as errors of a different task):
//   exo_error_m, tracker_error_m  mean over the movements of |reached - target| (Table 3's "mean of the
//                                 per-movement distances"), via exoskeleton kinematics and via tracker
//                                 (movements with a valid tracker position only);
//   task_time_s                   mean over trials of the summed active controller time (Table 4);
//   mean_charge_uC                mean applied pulse charge over every stimulated sample (charge > 0) of
//                                 every muscle while a movement ran (sample.movement >= 0);
//   stimulation_level             the same samples, each normalised to its muscle's calibrated usable
//                                 range, (q - threshold) / (max tolerated - threshold), then averaged:
//                                 0 = at the motor threshold, 1 = at the tolerance limit. This is the
//                                 fatigue / conditioning indicator: for the same task, a fatigued or
//                                 deconditioned muscle needs the controllers to drive it higher in its
//                                 range, a conditioned one lower. Normalising makes sessions with
//                                 re-calibrated thresholds (electrode placement, skin) comparable. The
//                                 range is the session's newest good calibration with a "stimulation"
//                                 object ({muscle: {threshold_uC, max_uC}}, as calibration.json), else
//                                 the one an earlier session of the patient used; NaN when there is none.
//                                 It can be below 0: ramps start under the threshold and count too;
//   charge_per_movement_uCs       the stimulation dose: sum over samples and muscles of q * 0.04 s while a
//                                 movement ran, divided by the number of movements.
// NaN marks a figure with no data (e.g. no completed trial).

#include "app/storage/trial_store.h"
#include "engine/common/stimulation_calibration.h"

#include <QtNumeric>

#include <optional>

namespace reachstim::reports {

struct SessionProgress {
  std::int64_t session_id = 0;
  QDate date;
  int trials = 0;     // every stored trial of the session
  int completed = 0;  // those with outcome completed (the figures below use these)
  int movements = 0;  // movements of the completed trials
  double exo_error_m = qQNaN();
  double tracker_error_m = qQNaN();
  double task_time_s = qQNaN();
  double mean_charge_uC = qQNaN();
  double stimulation_level = qQNaN();  // fraction of the calibrated range, see above
  double charge_per_movement_uCs = qQNaN();
};

// Any thread; not RT-safe. The figures of one session from its trials (all of them; only the completed
// ones enter the figures) and the calibrated ranges (std::nullopt: no stimulation_level).
SessionProgress sessionProgress(const storage::SessionInfo& session,
                                const std::vector<trials::TrialRecord>& trials,
                                const std::optional<StimulationCalibration>& ranges);

// Any thread; not RT-safe. The stimulation ranges of a calibration result; std::nullopt when it has no
// complete, valid "stimulation" object.
std::optional<StimulationCalibration> stimulationRanges(const QJsonObject& calibrationResult);

// Owning thread of the store; not RT-safe (loads every trial's samples). One row per session of the
// patient, oldest first; an error names the code when there is no such patient.
Result<std::vector<SessionProgress>> patientProgress(storage::TrialStore& store, const QString& patientCode);

}  // namespace reachstim::reports
