#include "devices/sim/virtual_patient.h"

#include "devices/sim/hand_kinematics.h"
#include "devices/sim/session_variation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace reachstim::sim {

Result<std::unique_ptr<VirtualPatient>> VirtualPatient::create(const SubjectParams& subject,
                                                               const VirtualPatientOptions& options) {
  if (!(options.step_s > 0.0 && options.step_s <= 0.01)) {
    return Error{"physics step must be in (0, 10 ms]"};
  }
  auto arm = ArmDynamics::create(subject, options.step_s, options.mjcf_path);
  if (!arm.ok()) {
    return Error{arm.error()};
  }
  return std::unique_ptr<VirtualPatient>(new VirtualPatient(subject, options, std::move(arm.value())));
}

VirtualPatient::VirtualPatient(const SubjectParams& subject, const VirtualPatientOptions& options,
                               std::unique_ptr<ArmDynamics> arm)
    : subject_(subject),
      options_(options),
      arm_(std::move(arm)),
      encoder_(subject.sensors, subject.seed * 2 + 1),
      tracker_(subject, subject.seed * 2 + 2),
      created_(subject) {
  const double delay = subject.stimulator_latency_s + subject.pure_delay_s;
  for (Muscle m : kAllMuscles) {
    muscles_[index(m)].configure(subject.muscles[index(m)], delay, subject.activation_tau1_s,
                                 subject.activation_tau2_s, options.step_s);
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    coils_[j].configure(subject.brake_engage_s, subject.brake_release_s, options.initial_brakes[j]);
  }
  setPose(options.initial_angles);
}

bool VirtualPatient::send(const MuscleArray& charge_uC) {
  if (faults_.stimulator_unplugged) {
    for (Muscle m : kAllMuscles) {
      output_uC_[index(m)] = 0.0;
      muscles_[index(m)].command(time(), 0.0);
    }
    return false;
  }
  if (faults_.stimulator_no_ack) {
    return false;
  }
  for (Muscle m : kAllMuscles) {
    const double q = charge_uC[index(m)];
    output_uC_[index(m)] = std::isfinite(q) ? std::clamp(q, 0.0, kMaxDeviceCharge_uC) : 0.0;
    muscles_[index(m)].command(time(), output_uC_[index(m)]);
  }
  return true;
}

void VirtualPatient::stopAll() {
  stopRequested_.store(true, std::memory_order_release);
}

void VirtualPatient::lockAllBrakes() {
  lockRequested_.store(true, std::memory_order_release);
}

void VirtualPatient::applyEmergencyRequests() {
  if (stopRequested_.exchange(false, std::memory_order_acq_rel)) {
    for (Muscle m : kAllMuscles) {
      output_uC_[index(m)] = 0.0;
      muscles_[index(m)].command(time(), 0.0);
    }
  }
  if (lockRequested_.exchange(false, std::memory_order_acq_rel)) {
    for (BrakeCoil& coil : coils_) {
      coil.command(true);
    }
  }
}

std::string VirtualPatient::description() const {
  return "virtual patient " + subject_.name;
}

ExoskeletonReading VirtualPatient::read() {
  if (faults_.freeze_encoders) {
    return last_reading_;
  }
  ExoskeletonReading r;
  const JointArray q = arm_->angles();
  for (std::size_t j = 0; j < kJointCount; ++j) {
    r.angles[j] = faults_.nan_angle[j] ? std::numeric_limits<double>::quiet_NaN()
                                       : encoder_.read(q[j]) + faults_.encoder_offset_rad[j];
    // The board senses the coil: a brake failing open (an open coil) reads unlocked.
    r.brakes_locked[j] = !faults_.brake_fails_open[j] && coils_[j].fraction() >= 0.5;
  }
  r.valid = !faults_.encoders_invalid;
  r.sample_time_s = time();
  last_reading_ = r;
  return r;
}

void VirtualPatient::inject(const FaultSpec& spec) {
  const std::size_t j = index(spec.joint);
  switch (spec.kind) {
    case FaultKind::EStop:
      break;  // the trial's own emergency stop, not a device fault
    case FaultKind::EncoderFreeze:
      faults_.freeze_encoders = true;
      break;
    case FaultKind::EncoderNan:
      faults_.nan_angle[j] = true;
      break;
    case FaultKind::EncoderJump:
      faults_.encoder_offset_rad[j] += kEncoderJumpRad;
      break;
    case FaultKind::StimNoAck:
      faults_.stimulator_no_ack = true;
      break;
    case FaultKind::StimUnplugged:
      faults_.stimulator_unplugged = true;
      break;
    case FaultKind::BrakeOpen:
      faults_.brake_fails_open[j] = true;
      break;
    case FaultKind::ExtraLoad:
      faults_.extra_load_Nm[j] += spec.torque_Nm;
      break;
    case FaultKind::TrackerLost:
      faults_.tracker_lost = true;
      break;
  }
}

void VirtualPatient::setBrakes(const BrakeArray& lock) {
  for (std::size_t j = 0; j < kJointCount; ++j) {
    coils_[j].command(lock[j]);
  }
}

TrackerSample VirtualPatient::latest() {
  return tracker_.latest(time());
}

void VirtualPatient::advance(double dt_s) {
  target_time_s_ += std::max(0.0, dt_s);
  while (static_cast<double>(steps_ + 1) * options_.step_s <= target_time_s_ + 1e-9) {
    physicsStep();
  }
}

void VirtualPatient::guideTo(const JointArray& target, double speed_rad_s) {
  guide_.start(arm_->angles(), target, speed_rad_s);
}

void VirtualPatient::releaseGuide() {
  guide_.release();
  arm_->setExtraDamping({});
}

bool VirtualPatient::guideSettled() const {
  return guide_.settled(arm_->angles(), arm_->velocities());
}

Eigen::Vector3d VirtualPatient::trueHandGlobal() const {
  const double weight = guide_.active() ? 1.0 - subject_.deflection.hands_carry_share : 1.0;
  return deflectedHandPosition(subject_, arm_->inertia(), arm_->angles(), muscle_Nm_, weight);
}

Eigen::Vector3d VirtualPatient::rigidHandGlobal() const {
  return rigidHandPosition(arm_->angles(), subject_.upper_arm_length_m, subject_.forearm_length_m,
                           subject_.humeral_rotation_rad);
}

double VirtualPatient::brakeHoldingFraction(Joint j) const {
  return faults_.brake_fails_open[index(j)] ? 0.0 : coils_[index(j)].fraction();
}

void VirtualPatient::setPose(const JointArray& q) {
  arm_->setState(q, {});
  friction_.reset();
}

// Spring (shoulder) and elastic band (elbow) weight support: a fraction c of the gravity torque,
// with a +-30 % of (1 - c) angle-dependent mismatch because a spring does not follow the sine law
// (VIRTUAL_PATIENT.md section 4 "gravity comp."). It never exceeds gravity: the arm always sinks
// slowly when nothing holds it (paper 2.2: intended slight under-compensation).
JointArray VirtualPatient::supportTorque(const JointArray& q, const JointArray& gravity) const {
  JointArray tau{};
  const auto share = [](double c, double angle) {
    const double mismatch = c > 0.0 ? 0.3 * (1.0 - c) / c : 0.0;
    return c * (1.0 + mismatch * std::sin(2.0 * angle));
  };
  const std::size_t u = index(Joint::ShoulderElevation), f = index(Joint::Elbow);
  tau[u] = -share(subject_.shoulder_compensation, q[u]) * gravity[u];
  tau[f] = -share(subject_.elbow_compensation, q[f]) * gravity[f];
  return tau;
}

void VirtualPatient::beginSessionDay(std::int64_t day, int earlierSessions) {
  const SubjectParams varied = sessionSubject(created_, day, earlierSessions);
  const std::lock_guard<std::mutex> hold(dayMutex_);
  pendingDay_.muscles = varied.muscles;
  pendingDay_.motion_threshold_uC = varied.motion_threshold_uC;
  pendingDay_.max_tolerated_uC = varied.max_tolerated_uC;
  dayPending_.store(true, std::memory_order_release);
}

void VirtualPatient::takeOverSessionDay() {
  if (!dayPending_.load(std::memory_order_acquire)) {
    return;
  }
  for (Muscle m : kAllMuscles) {
    if (output_uC_[index(m)] > 0.0 || muscles_[index(m)].activation() > 1e-3) {
      return;  // still stimulated, or its last contraction not yet decayed: the electrodes stay
    }
  }
  std::unique_lock<std::mutex> hold(dayMutex_, std::try_to_lock);
  if (!hold.owns_lock()) {
    return;  // being written just now: the next step takes it
  }
  subject_.muscles = pendingDay_.muscles;
  subject_.motion_threshold_uC = pendingDay_.motion_threshold_uC;
  subject_.max_tolerated_uC = pendingDay_.max_tolerated_uC;
  const double delay = subject_.stimulator_latency_s + subject_.pure_delay_s;
  for (Muscle m : kAllMuscles) {
    muscles_[index(m)].configure(subject_.muscles[index(m)], delay, subject_.activation_tau1_s,
                                 subject_.activation_tau2_s, options_.step_s);
  }
  dayPending_.store(false, std::memory_order_release);
}

void VirtualPatient::physicsStep() {
  applyEmergencyRequests();
  takeOverSessionDay();
  const double h = options_.step_s;
  const double t_end = static_cast<double>(steps_ + 1) * h;
  arm_->setExtraDamping(guide_.damping());
  arm_->beginStep();
  const JointArray q = arm_->angles();
  const JointArray v = arm_->velocities();

  JointArray applied{};
  for (Muscle m : kAllMuscles) {
    MuscleChannel& muscle = muscles_[index(m)];
    const std::size_t lj = index(muscle.params().length_joint);
    muscle.step(t_end, q[lj], v[lj]);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      applied[j] += muscle.params().coupling[j] * muscle.torque();
    }
  }
  muscle_Nm_ = applied;  // what the muscles push into the shells (the marker sees it)
  const ArmInertia& inertia = arm_->inertia();
  const JointArray gravity = gravityTorque(inertia.upper, inertia.fore, subject_, q);
  const JointArray support = supportTorque(q, gravity);
  JointArray residual{};
  for (std::size_t j = 0; j < kJointCount; ++j) {
    residual[j] = gravity[j] + support[j];
    const double tissue = -subject_.passive_stiffness[j] * (q[j] - subject_.passive_rest_rad[j]);
    applied[j] += support[j] + tissue + faults_.extra_load_Nm[j];
  }
  const JointArray hands = guide_.torque(h, q, residual);

  Eigen::Vector3d other = arm_->smoothForce();
  Eigen::Vector3d capacity, qv, qp;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    applied[j] += hands[j];
    other[j] += applied[j];
    const double fraction = coils_[j].step(h);
    const double brake = faults_.brake_fails_open[j] ? 0.0 : fraction * subject_.brake_holding_Nm[j];
    capacity[j] = subject_.bearing_friction_Nm[j] + brake;
    qv[j] = v[j];
    qp[j] = q[j];
  }
  friction_torque_ =
      friction_.solve(arm_->integratorMass(), other, qv, qp, capacity, subject_.brake_kinetic_ratio, h);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    applied[j] += friction_torque_[j];
  }
  arm_->finishStep(applied);
  ++steps_;

  if (tracker_.frameDue(t_end)) {
    tracker_.capture(t_end, trueHandGlobal(), !faults_.tracker_lost);
  }
}

}  // namespace reachstim::sim
