#pragma once
// The virtual patient: a simulated user in the 3-DoF exoskeleton behind the same device interfaces
// as the hardware (stimulator, exoskeleton encoders + brakes, hand tracker), advanced under a virtual
// clock. Physics: MuJoCo rigid bodies (arm_dynamics.h), NMES muscles (muscle_channel.h), spring and
// elastic-band weight support, passive tissue, Karnopp brakes (brake.h), sensors with noise and latency,
// a tracker that sees the exoskeleton's non-rigid deflection (hand_kinematics.h).
//
// Threads: ONE thread drives a VirtualPatient (the tick thread, or a test's main thread). Every method,
// including the device interfaces and the truth accessors, must be called from that thread, except the
// two emergency paths stopAll() and lockAllBrakes(), which any thread may call: they set an atomic
// request that the model applies before its next physics step (so a send() or setBrakes() of a tick
// that was already under way cannot undo them), and beginSessionDay(), which hands the day's muscles
// over the same way. Nothing allocates after create(): advance() and all
// interface methods are real-time safe.
//
// Typical tick: read() / latest() -> controller -> send() / setBrakes() -> advance(kSamplePeriod).

#include "devices/interfaces/arm_guide.h"
#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/fault_drill.h"
#include "devices/interfaces/hand_tracker.h"
#include "devices/interfaces/object_locator.h"
#include "devices/interfaces/patient_cues.h"
#include "devices/interfaces/session_day.h"
#include "devices/interfaces/simulation_clock.h"
#include "devices/interfaces/stimulator.h"
#include "devices/sim/arm_dynamics.h"
#include "devices/sim/brake.h"
#include "devices/sim/encoder_model.h"
#include "devices/sim/fault_injection.h"
#include "devices/sim/muscle_channel.h"
#include "devices/sim/subject.h"
#include "devices/sim/therapist_guide.h"
#include "devices/sim/tracker_model.h"
#include "engine/common/result.h"

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

namespace reachstim::sim {

inline constexpr double kMaxDeviceCharge_uC = 127.0 * 500.0 / 1000.0;  // I_max pw_max = 63.5 uC (paper 2.3)

struct VirtualPatientOptions {
  double step_s = 0.004;                        // physics step; 10 per 40 ms tick
  JointArray initial_angles{0.35, 0.10, 0.70};  // rad, per Joint; a relaxed rest pose
  BrakeArray initial_brakes{true, true, true};  // locked, as after power-up
  std::string mjcf_path;                        // empty = the MJCF compiled into the library
};

// Besides the three devices it offers the capabilities only a simulation has (devices/interfaces): its
// clock, the therapist's hands, the patient's visible cues and the objects on its table.
class VirtualPatient final : public Stimulator,
                             public Exoskeleton,
                             public HandTracker,
                             public SimulationClock,
                             public ArmGuide,
                             public PatientCues,
                             public ObjectLocator,
                             public FaultDrill,
                             public SessionDay {
 public:
  // Builds the patient. Any thread; not real-time safe.
  static Result<std::unique_ptr<VirtualPatient>> create(const SubjectParams& subject,
                                                        const VirtualPatientOptions& options = {});

  // --- Stimulator (tick thread; real-time safe) ---
  // Charges (uC) are clamped to [0, 63.5]; NaN counts as 0. Takes effect after the stimulator latency.
  bool send(const MuscleArray& charge_uC) override;
  // Any thread: zero output from the next physics step on; always works, even while not acknowledging.
  void stopAll() override;
  std::string description() const override;  // not real-time safe (builds a string)

  // --- Exoskeleton (tick thread; real-time safe) ---
  // Encoder angles now (noise 0.2 deg RMS, 0.1 deg steps); brakes_locked = coil engaged >= 50 %.
  ExoskeletonReading read() override;
  // Coils follow with 30 ms engage / 45 ms release delays.
  void setBrakes(const BrakeArray& lock) override;
  // Any thread: every coil commanded to lock before the next physics step.
  void lockAllBrakes() override;

  // --- HandTracker (tick thread; real-time safe) ---
  // The newest 30 Hz frame delivered ~50 ms after capture; time_s = capture time.
  TrackerSample latest() override;

  // --- Virtual clock (tick thread; real-time safe) ---
  void advance(double dt_s) override;  // integrates whole physics steps up to time() + dt_s
  double time() const override { return static_cast<double>(steps_) * options_.step_s; }

  // --- The therapist's hands (tick thread; real-time safe) ---
  // Moves the arm to `target` at about speed_rad_s and holds it there until releaseGuide(). Meant for
  // the unlocked arm: against locked brakes the hands push (up to 15 / 8 / 6 Nm) and may slip them.
  void guideTo(const JointArray& target, double speed_rad_s) override;
  // Hands off; the arm is left to brakes, springs and muscles.
  void releaseGuide() override;
  // The guided arm is at the target (within 0.3 deg) and still (below 0.5 deg/s).
  bool guideSettled() const override;

  // --- What the therapist sees and hears (PatientCues) ---
  double activation(Muscle m) const override { return muscles_[index(m)].activation(); }
  double toleratedCharge_uC(Muscle m) const override { return subject_.max_tolerated_uC[index(m)]; }

  // --- The objects on the table (ObjectLocator; outside the tick) ---
  // Each put down within +-2 cm of its place on the table, seen with the camera's lateral noise.
  std::vector<Eigen::Vector3d> locateObjects(const std::vector<std::string>& names,
                                             std::uint64_t seed) const override;

  // --- Truth for tests and benchmarks (tick thread; real-time safe) ---
  JointArray trueAngles() const { return arm_->angles(); }
  JointArray trueVelocities() const { return arm_->velocities(); }
  Eigen::Vector3d trueHandGlobal() const;   // where the marker is, deflection included
  Eigen::Vector3d rigidHandGlobal() const;  // equation (1) on the true angles and lengths
  const SubjectParams& subject() const { return subject_; }
  double muscleTorque(Muscle m) const { return muscles_[index(m)].torque(); }
  double fitness(Muscle m) const { return muscles_[index(m)].fitness(); }
  MuscleArray appliedCharge() const { return output_uC_; }
  double brakeTorque(Joint j) const { return friction_torque_[index(j)]; }  // friction of the last step
  bool jointStuck(Joint j) const { return friction_.stuck(j); }
  double brakeHoldingFraction(Joint j) const;  // 0 released .. 1 engaged (0 when failing open)
  // Teleports the arm to q at rest (test set-up). Tick thread; real-time safe.
  void setPose(const JointArray& q);
  // The MuJoCo part, for tests that compare against it.
  ArmDynamics& dynamics() { return *arm_; }

  // --- Fault injection (tick thread; real-time safe) ---
  void setFaults(const FaultInjection& faults) { faults_ = faults; }
  const FaultInjection& faults() const { return faults_; }
  // FaultDrill: the command line's fault kinds as FaultInjection switches (EStop is not a device fault and
  // is ignored here).
  void inject(const FaultSpec& spec) override;
  void clearFaults() override { faults_ = FaultInjection{}; }

  // --- The session's date (SessionDay; any thread but the tick's) ---
  // The subject this patient was created as, on that day (sim::sessionSubject): the muscles are replaced
  // at the first physics step with no charge on any channel, rested (a new day). Always varied from the
  // created subject, never from the previous day.
  void beginSessionDay(std::int64_t day, int earlierSessions) override;

 private:
  VirtualPatient(const SubjectParams& subject, const VirtualPatientOptions& options,
                 std::unique_ptr<ArmDynamics> arm);
  void physicsStep();
  void applyEmergencyRequests();  // the requests of stopAll() and lockAllBrakes(), on the model's thread
  void takeOverSessionDay();      // a pending beginSessionDay(), once nothing is stimulated
  JointArray supportTorque(const JointArray& q, const JointArray& gravity) const;

  SubjectParams subject_;
  VirtualPatientOptions options_;
  std::unique_ptr<ArmDynamics> arm_;
  std::array<MuscleChannel, kMuscleCount> muscles_{};
  std::array<BrakeCoil, kJointCount> coils_{};
  StickSlip friction_;
  TherapistGuide guide_;
  EncoderModel encoder_;
  TrackerModel tracker_;
  FaultInjection faults_{};
  long long steps_ = 0;
  double target_time_s_ = 0.0;
  MuscleArray output_uC_{};
  JointArray friction_torque_{};
  JointArray muscle_Nm_{};  // the muscles' torque per joint in the last step
  ExoskeletonReading last_reading_{};
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> lockRequested_{false};

  // The day's muscles, plain values so the tick copies them without allocating.
  struct DayMuscles {
    std::array<MuscleParams, kMuscleCount> muscles{};
    MuscleArray motion_threshold_uC{};
    MuscleArray max_tolerated_uC{};
  };
  const SubjectParams created_;  // beginSessionDay() varies this one
  std::mutex dayMutex_;          // the tick only try_locks it
  DayMuscles pendingDay_{};
  std::atomic<bool> dayPending_{false};
};

}  // namespace reachstim::sim
