#pragma once
// Beyond the paper: the tracker closes the last centimetres (issue 14). The paper's controller trusts the
// exoskeleton's kinematics; but the arm moves inside the shells (soft-tissue play, the sag the 12-pose
// calibration did not see) and the camera's depth is a little off (VIRTUAL_PATIENT.md 4.2), so the
// encoders say "on target" while the hand is 2-4 cm away. After a movement's joints are placed, this
// averages a few tracker samples (through the calibrated camera transform) and, when the hand is farther
// than the threshold from the target, proposes new joint targets that move the hand by the measured error
// (the hand moves with the exoskeleton), but only until it is aim_m from the target: every centimetre the
// exoskeleton is moved off its own target is a centimetre of error via the exoskeleton, and task success
// needs 3 cm via the tracker, not 0. The caller moves there through the same sequential mover and
// supervised tick, and checks again.
//
// Fewest joints first: each activation costs seconds (the shoulder's hold and cosine transition alone are
// 4 s, motion_config.h), so the elbow alone, the rotation alone, both, and only then all three joints (the
// inverse kinematics of the shifted aim) are tried, and the first whose predicted hand lands within
// threshold_m of the target is taken. The smaller sets move along the Jacobian's least-squares step.
//
// Bounds: at most max_corrections per movement, each shift at most max_step_m, the aim never farther
// than max_offset_m from the target, only inside the workspace and the joint limits, only on fresh valid
// tracker samples seen after the joints were placed (a lost tracker makes no correction). The charges
// stay the mover's, inside the calibrated limits the supervisor checks.
//
// Tick thread only; real-time safe (configure() too: it copies plain values).

#include "engine/common/arm.h"
#include "engine/common/tick_io.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/joint_limits.h"
#include "engine/kinematics/tracker_transform.h"

#include <Eigen/Core>

namespace reachstim::motion {

struct TrackerCorrectionConfig {
  bool enabled = true;
  // Correct when the averaged tracker hand is farther than this from the target. Far above the averaged
  // tracker noise (2.5-4 mm per sample, about 2 mm over 5 samples), so noise triggers no correction; 5 mm
  // below the 3 cm of task success, room for the one noisy sample the movement's report takes at its end.
  // Every correction costs about 3 s of active time (an elbow activation), so a lower threshold buys
  // accuracy the task does not need with time it does (S1-S5 with aim_m 1.5 cm, before corrections
  // after saturated placements: 2.0 cm took 70.5 s per task, 2.5 cm 63.6 s, both 19 of 25 trials).
  double threshold_m = 0.025;
  // The shift moves the hand to this distance from the target: far enough inside the threshold that a
  // placement missing by the mover's 1 deg (about 1 cm of hand) still ends within it.
  double aim_m = 0.010;
  int samples = 5;             // fresh valid tracker samples averaged before deciding
  double gather_s = 1.0;       // no `samples` within this long after the joints were placed: tracker lost
  double stale_s = 0.2;        // a sample older than this at the tick that reads it is not used
  int max_corrections = 2;     // per movement
  double max_step_m = 0.04;    // one correction shifts the exoskeleton's aim by at most this
  double max_offset_m = 0.06;  // the aim stays this close to the movement's own target
};

enum class TrackerCheck {
  Gathering,       // fewer than `samples` fresh tracker samples yet
  Within,          // the hand is within the threshold of the target: done
  Correct,         // move to correctedAngles(), then check again
  TrackerLost,     // not enough valid samples in gather_s: no correction
  LimitReached,    // max_corrections made already
  BelowTolerance,  // the shift would move no joint by the mover's tolerance: it would not move
  Refused,         // the corrected aim lies outside the workspace, the joint limits or max_offset_m
};

const char* name(TrackerCheck check);

class TrackerCorrection {
 public:
  // `tolerance_rad`: the mover's |r - y| rule (a joint nearer its target than this is not moved).
  void configure(const TrackerCorrectionConfig& config, const ArmGeometry& arm, const JointLimits& limits,
                 const TrackerTransform& tracker, double tolerance_rad);
  const TrackerCorrectionConfig& config() const { return config_; }

  // A movement toward `target_g` (global frame) begins: no correction made yet.
  void beginMovement(const Eigen::Vector3d& target_g);
  // The joints are placed and locked at `now_s`: gather tracker samples seen from then on.
  void beginCheck(double now_s);
  // One tick of the check: the tick's tracker sample (tracker frame) and encoder angles.
  TrackerCheck check(double now_s, const TrackerSample& sample, const JointArray& measured);

  const JointArray& correctedAngles() const { return corrected_; }
  double errorMeters() const { return error_m_; }  // averaged tracker distance at the last decision
  double shiftMeters() const { return shift_m_; }  // size of the last proposed shift
  int made() const { return made_; }

 private:
  TrackerCheck decide(const JointArray& measured);
  // The fewest-joints angles that move the hand by `shift`, within threshold_m of the target; false if
  // none is inside the joint limits and the workspace.
  bool fewestJoints(const Eigen::Vector3d& q, const Eigen::Vector3d& exo, const Eigen::Vector3d& error,
                    const Eigen::Vector3d& shift, Eigen::Vector3d& out) const;

  TrackerCorrectionConfig config_;
  ArmGeometry arm_;
  JointLimits limits_;
  TrackerTransform tracker_;
  double tolerance_rad_ = 0.0;

  Eigen::Vector3d target_g_{0, 0, 0};
  double checkStart_s_ = 0.0;
  double lastSample_s_ = -1e300;
  int gathered_ = 0;
  Eigen::Vector3d trackerSum_{0, 0, 0};
  Eigen::Vector3d exoSum_{0, 0, 0};
  int made_ = 0;
  double error_m_ = 0.0;
  double shift_m_ = 0.0;
  JointArray corrected_{};
};

}  // namespace reachstim::motion
