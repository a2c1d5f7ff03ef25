#pragma once
// The rigid-body part of the virtual patient: MuJoCo 2.2.2 with the exoskeleton/arm MJCF from
// resources/models/exo_arm.xml (compiled into the library and loaded through a VFS), its segment
// parameters overwritten from the subject. One physics step is split in two so the caller can
// compute brake torques from this step's mass matrix: beginStep() -> forces -> finishStep().
// Not copyable; owns the mjModel/mjData. Used by one thread.

#include "devices/sim/arm_inertia.h"
#include "devices/sim/subject.h"
#include "engine/common/result.h"

#include <Eigen/Core>

#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace reachstim::sim {

class ArmDynamics {
 public:
  // Loads the embedded MJCF (or `mjcf_path` when not empty) and fits it to the subject.
  // Any thread; not real-time safe (allocates, parses XML).
  static Result<std::unique_ptr<ArmDynamics>> create(const SubjectParams& subject, double step_s,
                                                     const std::string& mjcf_path = {});
  ~ArmDynamics();
  ArmDynamics(const ArmDynamics&) = delete;
  ArmDynamics& operator=(const ArmDynamics&) = delete;

  // Teleports the arm (angles per Joint) at rest. Tick thread; real-time safe.
  void setState(const JointArray& q, const JointArray& qdot);
  // Extra implicit damping per joint on top of tissue + bearing (the therapist's hands).
  // Tick thread; real-time safe.
  void setExtraDamping(const JointArray& damping);

  // Stage 1: kinematics, mass matrix, Coriolis/gravity and damping forces of the current state.
  // Tick thread; real-time safe.
  void beginStep();
  // After beginStep(): the matrix the integrator inverts, M + h diag(damping), per Joint.
  Eigen::Matrix3d integratorMass() const;
  // After beginStep(): passive (damping) minus bias (gravity, Coriolis) forces, per Joint.
  Eigen::Vector3d smoothForce() const;
  // Stage 2: applies `applied` (Nm per Joint), solves the joint limits, integrates one step.
  // Tick thread; real-time safe.
  void finishStep(const JointArray& applied);

  JointArray angles() const;      // per Joint, rad. Tick thread; real-time safe.
  JointArray velocities() const;  // per Joint, rad/s. Tick thread; real-time safe.
  // Physics step, s. Tick thread; real-time safe.
  double stepSize() const { return step_s_; }
  // The segment parameters MuJoCo was given. Tick thread; real-time safe.
  const ArmInertia& inertia() const { return inertia_; }
  // MuJoCo's own hand-marker position for the current angles (runs mj_forward; for tests).
  // Tick thread; not real-time critical but allocation-free.
  Eigen::Vector3d markerPositionFromMujoco();
  // Gravity forces from MuJoCo at the current angles with zero velocity (for tests).
  Eigen::Vector3d gravityFromMujoco();

 private:
  ArmDynamics() = default;
  void fitToSubject(const SubjectParams& subject);

  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  double step_s_ = 0.004;
  ArmInertia inertia_{};
  JointArray base_damping_{};
  std::array<int, kJointCount> qpos_adr_{}, dof_adr_{};
};

}  // namespace reachstim::sim
