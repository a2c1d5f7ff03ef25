#pragma once
// The sequential mover (paper 2.5.1, Figure 6): turns one movement command into joint targets and moves
// one joint at a time -- shoulder flexion/extension, then horizontal rotation, then elbow -- while the
// brakes hold the other two. A joint already within tolerance is not activated.
//
// Beyond the paper: every locked joint is watched; one that drifts more than the slip threshold from
// where it was locked is counted as a brake slip, and with slip correction it is driven back to its target
// before the next joint moves (the paper names brake slip its largest error source, section 4). A locked
// elbow sliding down is caught by the biceps until the elbow moves again (MotionConfig::elbow_slip_catch).
//
// configure() allocates (call it outside the tick); start(), step() and abort() run in the tick thread
// and are real-time safe.

#include "engine/common/stimulation_calibration.h"
#include "engine/common/telemetry.h"
#include "engine/common/tick_io.h"
#include "engine/control/pole_placement.h"
#include "engine/kinematics/arm_geometry.h"
#include "engine/kinematics/joint_limits.h"
#include "engine/motion/elbow_law.h"
#include "engine/motion/joint_activation.h"
#include "engine/motion/movement_command.h"
#include "engine/motion/movement_learning.h"
#include "engine/motion/rotation_law.h"
#include "engine/motion/shoulder_law.h"

#include <array>

namespace reachstim::motion {

struct MoverSetup {
  ArmGeometry arm;
  JointLimits limits;
  StimulationCalibration stimulation;
  control::RstDesign shoulder;
  MotionConfig config;
};

struct MoverTick {
  ActuatorCommand command;                                         // charges and brakes for this tick
  JointArray reference{kNoReference, kNoReference, kNoReference};  // NaN for joints not controlled
  int active_joint = -1;
  JointPhase phase = JointPhase::Idle;
  std::array<bool, kJointCount> slipped{};  // a slip episode began on these joints in this tick (any number)
};

class SequentialMover {
 public:
  SequentialMover();

  // Allocates; call outside the tick.
  void configure(const MoverSetup& setup);
  const MoverSetup& setup() const { return setup_; }

  // The angles the next relative command (ShoulderBy, ElbowBy) starts from; the mover keeps them updated.
  void setStoredReferences(const JointArray& references) { storedReferences_ = references; }
  const JointArray& storedReferences() const { return storedReferences_; }
  // The intensities the controllers start from (carried from one activation to the next).
  void setStoredIntensities(double shoulder_uC, double elbow_uC);

  // Beyond the paper: the learned start charges (movement_learning.h) the next movements use and update.
  void setLearning(const MovementLearning& learning) { learning_ = learning; }
  const MovementLearning& learning() const { return learning_; }
  MovementLearning& learning() { return learning_; }

  // Begins a movement; false (and failureReason()) when the target cannot be reached. `learningKey` names
  // the movement across repetitions (its ordinal in the task); -1 = neither use nor update the learning.
  bool start(const MovementCommand& command, const JointArray& measured, int learningKey = -1);
  // `holdWhileIdle`: while the mover is not busy, a caught forearm is still held and a lock's release goes
  // on (the task's tracker check, the questions between movements); false when nothing may be stimulated
  // between movements (the therapist's pause). The catch is kept and holds again once a movement starts.
  MoverTick step(const JointArray& measured, bool holdWhileIdle = false);
  void abort();

  bool busy() const { return busy_; }
  MovementOutcome outcome() const { return outcome_; }
  const JointArray& targets() const { return targets_; }
  int slips() const { return slips_; }
  int corrections() const { return corrections_; }
  double activeSeconds() const { return activeSeconds_; }
  const char* failureReason() const { return failure_; }
  double storedShoulderIntensity() const { return shoulderLaw_.storedIntensity(); }
  double storedElbowIntensity() const { return elbowLaw_.lastIntensity(); }

 private:
  bool resolveTargets(const MovementCommand& command, const JointArray& measured);
  void beginNextJoint(const JointArray& measured);
  int nextCorrection(const JointArray& measured) const;
  void finishJoint(int joint, const JointArray& measured);
  void watchLockedJoints(const JointArray& measured, MoverTick& tick);
  void catchSlidingElbow();
  // The biceps on the locked forearm: the lock's release (elbow_release_s) and the catch's hold.
  void holdCaughtElbow(MoverTick& tick);
  void setFailure(const char* text);
  void beginActivation(int joint, const JointArray& measured, bool correction);
  void commitLearning(const JointArray& measured);

  MoverSetup setup_;
  ShoulderLaw shoulderLaw_;
  RotationLaw rotationLaw_;
  ElbowLaw elbowLaw_;
  std::array<JointActivation, kJointCount> activations_;
  std::array<JointLaw*, kJointCount> laws_;

  JointArray targets_{};
  JointArray storedReferences_{};
  JointArray lockAngles_{};
  bool lockAnglesKnown_ = false;
  JointArray lastMeasured_{};  // the angles of the last step()
  bool activeBrakeHeld_ =
      false;  // the active joint's brake was told to hold in the last step() (ramp-up, lock)
  // The joint abort() locked while its brake was released: the brake engages within a tick, so the next
  // step() anchors its slip watch where the engaged brake holds it (still coasting in the stop's tick is
  // not a slip yet).
  int anchorAtNextStep_ = -1;
  // MotionConfig::elbow_slip_catch: the biceps charge holding a locked elbow that began to slide down;
  // 0 = none. Kept across movements until the elbow's own activation or abort().
  double elbowCatch_uC_ = 0.0;
  // MotionConfig::elbow_release_s: the biceps charge the forearm was locked with, and the ticks of its
  // release left.
  double releaseFrom_uC_ = 0.0;
  int releaseLeft_ = 0;
  int releaseTicks_ = 0;
  bool stopped_ = false;                  // abort() ended the movement: nothing is caught until start()
  bool elbowSlidSinceConfigure_ = false;  // a catch fired since configure() (one trial)
  // Per joint: ticks without drift since the last slip detection, -1 when no slip episode is open.
  static constexpr int kSlipEpisodeEndTicks = 25;
  std::array<int, kJointCount> quietTicks_{-1, -1, -1};
  std::array<bool, kJointCount> handled_{};
  std::array<bool, kJointCount> slipped_{};
  std::array<int, kJointCount> correctionCount_{};
  int nextInSequence_ = 0;
  int settleTicks_ = 0;        // ticks left watching the placed joints before the movement ends
  bool settled_ = false;       // the watch after the last placed joint is over
  bool anyActivated_ = false;  // nothing moved: nothing to watch
  int activeJoint_ = -1;
  bool busy_ = false;
  MovementOutcome outcome_ = MovementOutcome::Reached;
  int slips_ = 0;
  int corrections_ = 0;
  double activeSeconds_ = 0.0;
  char failure_[160] = {};

  MovementLearning learning_;
  int learningKey_ = -1;
  std::array<bool, kJointCount> correcting_{};        // the joint's running activation is a slip correction
  std::array<double, kJointCount> pendingOnset_{};    // NaN: nothing to learn from this movement
  std::array<double, kJointCount> pendingDefault_{};  // the law's own start for this movement
};

}  // namespace reachstim::motion
