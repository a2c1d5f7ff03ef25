#pragma once
// The trial report files that `reachstim-cli trial`, `reachstim-cli export` and the GUI write. Their
// headers are contracts read by other programs: columns are only ever added at the end. The movements'
// speed_at_lock_* / slide_after_lock_* columns are engine/trials/lock_metrics.h's figures (empty for a
// joint not moved or not locked again within the movement).

#include "engine/trials/trial_record.h"

#include <QString>

#include <vector>

namespace reachstim::reports {

inline constexpr const char* kMovementsHeader =
    "subject,trial,movement,start_s,end_s,duration_s,target_x,target_y,target_z,exo_x,exo_y,exo_z,"
    "tracker_x,tracker_y,tracker_z,slips,error_exo_m,error_tracker_m,outcome,corrections,"
    "speed_at_lock_theta_u_deg_s,slide_after_lock_theta_u_deg,speed_at_lock_phi_u_deg_s,slide_after_lock_phi_"
    "u_deg,"
    "speed_at_lock_theta_f_deg_s,slide_after_lock_theta_f_deg";
inline constexpr const char* kTimeseriesHeader =
    "subject,trial,time_s,theta_u,phi_u,theta_f,ref_theta_u,ref_phi_u,ref_theta_f,q_biceps,q_deltoid_ant,"
    "q_deltoid_med,q_deltoid_post,brake_theta_u,brake_phi_u,brake_theta_f,phase,movement,tracker_x_k,"
    "tracker_y_k,tracker_z_k";
inline constexpr const char* kEventsHeader = "subject,trial,time_s,kind,detail";

// Text of the timeseries `phase` column: "idle" or "<phase>:<joint>", e.g. "active:theta_u".
QString phaseText(int activeJoint, int phase);

// Each writes all given trials into one file; false and *error on failure (nothing is thrown).
bool writeMovementsCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error);
bool writeTimeseriesCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error);
bool writeEventsCsv(const QString& path, const std::vector<trials::TrialRecord>& trials, QString* error);

}  // namespace reachstim::reports
