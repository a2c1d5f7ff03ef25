#include "engine/motion/sequential_mover.h"

#include "engine/common/c_format.h"

#include "engine/kinematics/inverse_kinematics.h"

#include <cmath>
#include <cstdio>

namespace reachstim::motion {

namespace {
constexpr int kShoulder = static_cast<int>(index(Joint::ShoulderElevation));
constexpr int kRotation = static_cast<int>(index(Joint::ShoulderRotation));
constexpr int kElbow = static_cast<int>(index(Joint::Elbow));
}  // namespace

SequentialMover::SequentialMover()
    : activations_{JointActivation(shoulderLaw_, setup_.config), JointActivation(rotationLaw_, setup_.config),
                   JointActivation(elbowLaw_, setup_.config)},
      laws_{&shoulderLaw_, &rotationLaw_, &elbowLaw_} {}

void SequentialMover::configure(const MoverSetup& setup) {
  setup_ = setup;
  elbowCatch_uC_ = 0.0;
  releaseLeft_ = 0;
  elbowSlidSinceConfigure_ = false;
  releaseTicks_ = static_cast<int>(std::lround(setup_.config.elbow_release_s / kSamplePeriod));
  stopped_ = false;
  const auto& stim = setup_.stimulation;
  // The shoulder's charge bottoms out at the threshold (ours may relax below it: MotionConfig).
  shoulderLaw_.configure(setup_.shoulder, muscle(stim, Muscle::DeltoidMedial).threshold_uC,
                         muscle(stim, Muscle::DeltoidMedial).max_uC, setup_.config);
  rotationLaw_.configure(setup_.config.rotation_slope_uC, muscle(stim, Muscle::DeltoidAnterior).max_uC,
                         muscle(stim, Muscle::DeltoidPosterior).max_uC, setup_.config.rotation_learned_ramp_s,
                         approachSpeedBound(setup_.config.rotation_speed_limit_rad_s, setup_.config));
  elbowLaw_.configure(muscle(stim, Muscle::Biceps).max_uC, setup_.config);
  activations_[kRotation].setLeadTime(setup_.config.rotation_lead_s);
  activations_[kElbow].setLeadTime(setup_.config.elbow_lead_s);
  activations_[kRotation].setLockBand(setup_.config.rotation_lock_band_rad);
  activations_[kElbow].setLockBand(setup_.config.elbow_lock_band_rad);
}

void SequentialMover::setStoredIntensities(double shoulder_uC, double elbow_uC) {
  shoulderLaw_.setStoredIntensity(shoulder_uC);
  elbowLaw_.setLastIntensity(elbow_uC);
}

void SequentialMover::setFailure(const char* text) {
  std::snprintf(failure_, sizeof failure_, "%s", text);
}

bool SequentialMover::resolveTargets(const MovementCommand& command, const JointArray& measured) {
  targets_ = storedReferences_;
  switch (command.kind) {
    case MovementKind::HandToPosition: {
      // Of two admissible solutions take the one nearer the current pose, so the arm does not swing over.
      const IkSolution ik =
          solveInverseKinematics(setup_.arm, command.target_g,
                                 Eigen::Vector3d(measured[0], measured[1], measured[2]), setup_.limits);
      if (!ik.ok) {
        if (ik.failure == IkFailure::TooFar || ik.failure == IkFailure::TooClose ||
            ik.failure == IkFailure::JointRange) {
          formatC(failure_, sizeof failure_, "target is %.1f cm outside the workspace (%s)",
                  ik.outside_m * 100.0,
                  ik.failure == IkFailure::TooFar     ? "too far"
                  : ik.failure == IkFailure::TooClose ? "too close"
                                                      : "joint range");
        } else {
          setFailure(ik.failure == IkFailure::NotFinite ? "target is not finite"
                                                        : "the arm geometry or joint limits are not usable");
        }
        return false;
      }
      targets_ = {ik.angles[0], ik.angles[1], ik.angles[2]};
      break;
    }
    // Commands 2 and 3 (paper 2.5) change one joint; the other two stay braked where they are.
    case MovementKind::ShoulderBy:
      targets_ = measured;
      targets_[kShoulder] = storedReferences_[kShoulder] + command.delta_rad;
      break;
    case MovementKind::ElbowBy:
      targets_ = measured;
      targets_[kElbow] = storedReferences_[kElbow] + command.delta_rad;
      break;
    case MovementKind::ToJointAngles:
      targets_ = command.angles;
      break;
  }
  const Eigen::Vector3d t(targets_[0], targets_[1], targets_[2]);
  if (!t.allFinite() || !setup_.limits.contains(t, 1e-6)) {
    setFailure("target angles outside the exoskeleton's joint range");
    return false;
  }
  return true;
}

bool SequentialMover::start(const MovementCommand& command, const JointArray& measured, int learningKey) {
  failure_[0] = '\0';
  stopped_ = false;
  learningKey_ = setup_.config.learning ? learningKey : -1;
  pendingOnset_.fill(std::nan(""));
  slips_ = 0;
  corrections_ = 0;
  activeSeconds_ = 0.0;
  outcome_ = MovementOutcome::Reached;
  handled_ = {};
  slipped_ = {};
  correctionCount_ = {};
  if (!resolveTargets(command, measured)) {
    outcome_ = MovementOutcome::Unreachable;
    busy_ = false;
    return false;
  }
  if (!lockAnglesKnown_) {
    lockAngles_ = measured;
    lockAnglesKnown_ = true;
  }
  storedReferences_ = targets_;
  busy_ = true;
  settled_ = false;
  settleTicks_ = 0;
  anyActivated_ = false;
  nextInSequence_ = 0;
  activeJoint_ = -1;
  beginNextJoint(measured);
  return true;
}

int SequentialMover::nextCorrection(const JointArray& measured) const {
  if (!setup_.config.slip_correction) {
    return -1;
  }
  for (int j = 0; j < static_cast<int>(kJointCount); ++j) {
    const bool off = std::abs(measured[j] - targets_[j]) > setup_.config.slip_threshold_rad;
    // A joint whose law locked it on target but that settled off it without slipping 1.5 deg from the
    // lock (locked 1 deg past, slid 1 deg on) is as far off as one that slipped.
    const bool settledOff =
        setup_.config.correct_settled_off && settled_ && activations_[j].end() == JointEnd::Reached;
    if (handled_[j] && (slipped_[j] || settledOff) && off &&
        correctionCount_[j] < setup_.config.max_corrections_per_joint) {
      return j;
    }
  }
  return -1;
}

void SequentialMover::beginNextJoint(const JointArray& measured) {
  activeJoint_ = -1;
  // A joint that slipped after it was placed goes first, so it is right before the next joint moves.
  if (const int j = nextCorrection(measured); j >= 0) {
    ++correctionCount_[j];
    ++corrections_;
    slipped_[j] = false;
    beginActivation(j, measured, true);
    return;
  }
  while (nextInSequence_ < static_cast<int>(kJointCount)) {
    const int j = nextInSequence_++;
    handled_[j] = true;
    slipped_[j] = false;
    if (std::abs(targets_[j] - measured[j]) < setup_.config.tolerance_rad) {
      continue;  // already there: the brake stays locked
    }
    beginActivation(j, measured, false);
    return;
  }
  // Every joint is placed. Watch them a little longer: a joint that slides through its brake after the
  // lock shows here, is corrected (with slip correction) and counts against this movement.
  if (anyActivated_ && !settled_ && settleTicks_ == 0 && setup_.config.settle_s > 0.0) {
    settleTicks_ = std::max(1, static_cast<int>(std::lround(setup_.config.settle_s / kSamplePeriod)));
    return;
  }
  busy_ = false;
  commitLearning(measured);
  if (outcome_ == MovementOutcome::Reached) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      if (std::abs(measured[j] - targets_[j]) > setup_.config.slip_threshold_rad) {
        outcome_ = MovementOutcome::OffTarget;  // "Reached" must mean the arm is there
      }
    }
  }
}

void SequentialMover::beginActivation(int joint, const JointArray& measured, bool correction) {
  activeJoint_ = joint;
  activeBrakeHeld_ = true;  // an activation starts by ramping up against the locked brake
  settled_ = false;
  anyActivated_ = true;
  correcting_[static_cast<std::size_t>(joint)] = correction;
  JointLaw& law = *laws_[static_cast<std::size_t>(joint)];
  law.setLearnedStart(std::nan(""));  // nothing left over from an activation that was aborted in its ramp
  const bool learns = !correction && learningKey_ >= 0 && law.learnable();
  if (learns) {
    pendingDefault_[static_cast<std::size_t>(joint)] = law.ownStart();
    if (const LearnedStart* learned = learning_.find(learningKey_, joint)) {
      law.setLearnedStart(learned->start_uC);
    }
  }
  if (joint == kElbow && elbowCatch_uC_ > 0.0) {
    law.setLearnedStart(elbowCatch_uC_);  // the caught forearm hangs on this charge: start from it
  }
  activations_[joint].begin(targets_[joint], measured[joint]);
  quietTicks_[joint] = -1;  // an episode before this activation must not swallow a slip after it
}

// A placed joint that ended within the slip threshold teaches its onset; one that did not pulls the learned
// start back toward the law's own rule.
void SequentialMover::commitLearning(const JointArray& measured) {
  for (int j = 0; j < static_cast<int>(kJointCount); ++j) {
    const double onset = pendingOnset_[static_cast<std::size_t>(j)];
    if (std::isnan(onset)) {
      continue;
    }
    const JointLaw& law = *laws_[static_cast<std::size_t>(j)];
    if (std::abs(measured[j] - targets_[j]) > setup_.config.slip_threshold_rad) {
      learning_.backOff(learningKey_, j, pendingDefault_[static_cast<std::size_t>(j)]);
    } else {
      learning_.learn(learningKey_, j, onset, setup_.config.learning_gain, law.lowerBound(),
                      law.upperBound());
    }
  }
  pendingOnset_.fill(std::nan(""));
}

void SequentialMover::finishJoint(int joint, const JointArray& measured) {
  const auto& activation = activations_[joint];
  if (!correcting_[static_cast<std::size_t>(joint)] && learningKey_ >= 0 && activation.law().learnable()) {
    // Only an activation that ended by the error rule says what the movement needed.
    pendingOnset_[static_cast<std::size_t>(joint)] =
        activation.end() == JointEnd::Reached ? activation.onsetSignal() : std::nan("");
  }
  activeSeconds_ += activation.activeSeconds();
  // Only where the elbow's brake has let the forearm slide in this trial: the release tires the biceps.
  const bool releases = !setup_.config.elbow_release_after_a_slide || elbowSlidSinceConfigure_;
  if (joint == kElbow && releaseTicks_ > 0 && releases) {
    releaseFrom_uC_ = elbowLaw_.lastIntensity();
    releaseLeft_ = releaseTicks_;
  }
  lockAngles_[joint] = measured[joint];
  quietTicks_[joint] = -1;
  const JointEnd end = activation.end();
  // Report the worst way any joint ended.
  if (end == JointEnd::TimedOut) {
    outcome_ = MovementOutcome::TimedOut;
  } else if (end == JointEnd::Saturated && outcome_ != MovementOutcome::TimedOut) {
    outcome_ = MovementOutcome::Saturated;
  }
}

void SequentialMover::watchLockedJoints(const JointArray& measured, MoverTick& tick) {
  if (!lockAnglesKnown_) {
    // Every brake is locked until the first activation: a joint that slides before it is a slip too.
    lockAngles_ = measured;
    lockAnglesKnown_ = true;
    return;
  }
  for (int j = 0; j < static_cast<int>(kJointCount); ++j) {
    if (j == anchorAtNextStep_) {
      lockAngles_[j] = measured[j];
      anchorAtNextStep_ = -1;
      continue;
    }
    // The active joint is watched while its ramp-up still holds the brake (paper 2.5.2: the charge builds
    // up against the locked joint), not once the brake is released.
    if (j == activeJoint_ && activations_[j].busy() && activations_[j].phase() != JointPhase::RampUp) {
      continue;
    }
    const bool drifted = std::abs(measured[j] - lockAngles_[j]) > setup_.config.slip_threshold_rad;
    // In its release the forearm is caught at a smaller slide: the biceps still pulls, so it comes back in
    // less than its full delay.
    const double catchAt =
        releaseLeft_ > 0 ? setup_.config.elbow_release_catch_rad : setup_.config.slip_threshold_rad;
    if (j == kElbow && lockAngles_[j] - measured[j] > catchAt) {
      catchSlidingElbow();
    }
    if (drifted) {
      // One episode is counted once, however far the joint slides; the watch follows it.
      if (quietTicks_[j] < 0) {
        ++slips_;
        tick.slipped[static_cast<std::size_t>(j)] = true;
      }
      slipped_[j] = true;
      lockAngles_[j] = measured[j];
      quietTicks_[j] = 0;
    } else if (quietTicks_[j] >= 0 && ++quietTicks_[j] >= kSlipEpisodeEndTicks) {
      quietTicks_[j] = -1;  // still for a second: a further drift is a new episode
    }
  }
}

// Gravity extends the forearm: until the elbow moves again, the biceps holds the locked elbow with the
// charge it was last locked with (the closed loop's own, so within the calibrated maximum).
void SequentialMover::catchSlidingElbow() {
  const bool elbowControlled = activeJoint_ == kElbow && activations_[kElbow].busy() &&
                               activations_[kElbow].phase() != JointPhase::RampUp;
  if (setup_.config.elbow_slip_catch && !stopped_ && !elbowControlled) {
    elbowCatch_uC_ = std::max(elbowCatch_uC_, elbowLaw_.lastIntensity());
    elbowSlidSinceConfigure_ = true;
  }
}

void SequentialMover::holdCaughtElbow(MoverTick& tick) {
  double& biceps = tick.command.charge_uC[index(Muscle::Biceps)];
  if (releaseLeft_ > 0) {
    --releaseLeft_;
    biceps = std::max(biceps, releaseFrom_uC_ * releaseLeft_ / releaseTicks_);
  }
  if (elbowCatch_uC_ > 0.0) {
    biceps = std::max(biceps, elbowCatch_uC_);  // in the elbow's ramp-up: whichever holds more
  }
}

MoverTick SequentialMover::step(const JointArray& measured, bool holdWhileIdle) {
  MoverTick tick;
  lastMeasured_ = measured;
  watchLockedJoints(measured, tick);
  if (!busy_) {
    if (holdWhileIdle) {
      holdCaughtElbow(tick);
    } else {
      releaseLeft_ = 0;  // nothing stimulates: the brake alone holds the forearm
    }
    return tick;
  }
  if (activeJoint_ < 0) {
    if (settleTicks_ > 0 && --settleTicks_ == 0) {
      settled_ = true;
      beginNextJoint(measured);
    }
    holdCaughtElbow(tick);
    return tick;
  }
  auto& activation = activations_[activeJoint_];
  const JointTick jt = activation.step(measured[activeJoint_]);
  tick.active_joint = activeJoint_;
  tick.phase = jt.phase;
  activation.law().applyCharges(jt.signal, tick.command.charge_uC);
  if (activeJoint_ == kElbow && jt.phase != JointPhase::RampUp) {
    elbowCatch_uC_ = 0.0;  // the elbow's own law holds it now
    releaseLeft_ = 0;
  }
  holdCaughtElbow(tick);
  tick.command.brakes_lock[activeJoint_] = jt.brake_locked;
  activeBrakeHeld_ = jt.brake_locked;
  tick.reference[activeJoint_] = jt.reference;
  if (activation.phase() == JointPhase::Done) {
    finishJoint(activeJoint_, measured);
    beginNextJoint(measured);
  }
  return tick;
}

void SequentialMover::abort() {
  for (auto& activation : activations_) {
    activation.abort();
  }
  if (activeJoint_ >= 0 && lockAnglesKnown_) {
    // The stop locks the active joint: from then on it is watched like any locked joint, so a forearm
    // that goes on sliding after the stop is a slip of its own (a reported one). It is measured from where
    // the brake holds it, as the soak's check measures it: where it is now if its brake already held it
    // (a ramp-up), else where the brake catches it one tick later.
    if (activeBrakeHeld_) {
      lockAngles_[activeJoint_] = lastMeasured_[activeJoint_];
    } else {
      anchorAtNextStep_ = activeJoint_;
    }
    quietTicks_[activeJoint_] = -1;
  }
  if (busy_) {
    outcome_ = MovementOutcome::Aborted;
  }
  busy_ = false;
  stopped_ = true;
  elbowCatch_uC_ = 0.0;
  releaseLeft_ = 0;
  activeJoint_ = -1;
}

}  // namespace reachstim::motion
