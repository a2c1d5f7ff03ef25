#include "app/bedside/simulated_setup.h"

#include "app/bedside/headless_bedside.h"
#include "app/bedside/threshold_poses.h"
#include "engine/kinematics/calibration_poses.h"
#include "engine/kinematics/joint_limits.h"
#include "engine/setup/holding_check.h"
#include "engine/setup/pose_calibration_procedure.h"
#include "engine/setup/teach_recording.h"
#include "engine/setup/threshold_procedure.h"

#include <cmath>
#include <string>

namespace reachstim::bedside {

namespace {

constexpr double kDeg = M_PI / 180.0;

// After the supervisor latched: the brakes locked and the stimulation stopped in that tick, and the
// simulated hands let go at once, as in the wizard (SupervisedActivity); the set-up ends with the reason.
Error safetyStop(HeadlessBedside& bedside, const char* during) {
  bedside.hands().releaseGuide();
  return Error{std::string("safety stop ") + during + ": " + bedside.faultReason()};
}

void announce(const SimulatedSetupOptions& options, const std::string& phase,
              const HeadlessBedside& bedside) {
  if (options.phase_started) {
    options.phase_started(phase, bedside.time());
  }
}

// The order the therapist ramps the muscles in: the medial deltoid first (the shoulder cannot be controlled
// without its onset).
constexpr Muscle kRampOrder[] = {Muscle::DeltoidMedial, Muscle::DeltoidAnterior, Muscle::DeltoidPosterior,
                                 Muscle::Biceps};

Result<StimulationCalibration> findThresholds(HeadlessBedside& bedside, const PatientCues& patient,
                                              const SimulatedSetupOptions& options) {
  setup::ThresholdProcedure procedure;
  for (const Muscle m : kRampOrder) {
    announce(options, "thresholds " + std::string(name(m)), bedside);
    if (!bedside.placeArm(thresholdPose(m), options.guide_speed_rad_s)) {
      return Error{"the therapist could not place the arm for the " + std::string(name(m)) + " threshold"};
    }
    const double direction = motionDirection(m);
    const std::size_t joint = index(setup::jointOf(m));
    procedure.start(m);
    double start = 0.0;
    bool first = true;
    while (procedure.state() == setup::ThresholdProcedure::State::Ramping) {
      const bool running = bedside.tick([&](const SensorFrame& frame) {
        if (first) {
          start = frame.angles[joint];  // where the joint was when the ramp began
          first = false;
        }
        // The therapist sees the contraction under the skin (paper 2.3: "onset of a visible muscle
        // contraction") or the joint starting to move in the muscle's direction, whichever comes first.
        const bool contraction = patient.activation(m) > options.visible_activation;
        const bool motion = direction * (frame.angles[joint] - start) > options.visible_motion_rad;
        if (!procedure.thresholdFound(m) && (contraction || motion)) {
          procedure.motionVisible();
        }
        if (procedure.charge() >= patient.toleratedCharge_uC(m)) {
          procedure.maximumTolerated();  // the simulated user says stop here
        }
        return procedure.step(frame);
      });
      if (!running) {
        return Error{std::string("safety stop during the threshold search: ") + bedside.faultReason()};
      }
      if (procedure.charge() >= 39.99) {
        procedure.maximumTolerated();  // search limit reached without a complaint
      }
    }
    bedside.wait(1.0);
  }
  if (!procedure.complete()) {
    return Error{
        "no visible medial-deltoid onset below the tolerated maximum: the shoulder cannot be controlled"};
  }
  return procedure.result();
}

Result<PoseCalibrationResult> calibratePoses(HeadlessBedside& bedside, const SimulatedSetupOptions& options,
                                             std::vector<CalibrationPose>& recorded) {
  announce(options, "poses", bedside);
  setup::PoseCalibrationProcedure procedure;
  procedure.configure(suggestedCalibrationPoses(), options.pose_loading);
  for (int attempt = 0; attempt < 2 && !procedure.allRecorded(); ++attempt) {
    for (int i = procedure.nextPending(); i >= 0 && i < procedure.poseCount(); ++i) {
      if (procedure.state(i) == setup::PoseCalibrationProcedure::PoseState::Recorded) {
        continue;
      }
      const Eigen::Vector3d& s = procedure.suggested(i);
      bool running = true;
      const bool resting = procedure.loading(i) == setup::PoseLoading::RestingInShells;
      if (resting) {
        // Placed, the brakes lock and the hands let go: the arm records resting in its shells.
        bedside.placeArm({s[0], s[1], s[2]}, options.pose_guide_speed_rad_s);
        running = !bedside.latched();
      } else {
        bedside.hands().guideTo({s[0], s[1], s[2]}, options.pose_guide_speed_rad_s);
        ActuatorCommand free = ActuatorCommand::safe();
        free.brakes_lock = {false, false, false};
        for (double t = 0; running && t < 20.0 && !bedside.hands().guideSettled(); t += kSamplePeriod) {
          running = bedside.tick([&](const SensorFrame&) { return free; });
        }
      }
      if (running) {
        procedure.record(i);  // the therapist holds the arm still, or has let go of it, while it records
      }
      while (running && procedure.state(i) == setup::PoseCalibrationProcedure::PoseState::Recording) {
        running = bedside.tick([&](const SensorFrame& frame) { return procedure.step(frame); });
      }
      if (!running) {
        return safetyStop(bedside, "while recording the poses");
      }
      if (resting && procedure.loading(i) == setup::PoseLoading::CarriedByHands) {
        --i;  // the brakes could not hold it resting: the therapist takes the arm and records it held, now
      }
    }
  }
  bedside.wait(0.2);  // brakes lock while the therapist still holds the last pose
  bedside.hands().releaseGuide();
  recorded = procedure.recorded();
  return procedure.fit();
}

// The supervisor stopped the step response; when a locked joint had already slid through its brake
// (the step's holding watch), that is what the therapist reads first.
Error stepStopped(HeadlessBedside& bedside, const setup::StepResponseProcedure& procedure, const char* when) {
  std::string reason = std::string("safety stop ") + when + " the step response: " + bedside.faultReason();
  if (procedure.lockedJointSlid()) {
    reason = "step response: " + procedure.identify().error() + " (" + reason + ")";
  }
  return Error{reason};
}

Result<setup::StepResponseProcedure> recordStep(HeadlessBedside& bedside, const MuscleCalibration& dm,
                                                const SimulatedSetupOptions& options) {
  announce(options, "step response", bedside);
  if (!bedside.placeArm(options.rest, options.guide_speed_rad_s)) {
    return Error{"the therapist could not place the arm for the step response"};
  }
  setup::StepResponseProcedure procedure;
  procedure.start(dm);
  while (procedure.state() != setup::StepResponseProcedure::State::Recorded &&
         procedure.state() != setup::StepResponseProcedure::State::Stopped) {
    if (!bedside.tick([&](const SensorFrame& frame) { return procedure.step(frame); })) {
      return stepStopped(bedside, procedure, "during");
    }
  }
  for (double t = 0.0; t < 1.0; t += kSamplePeriod) {
    if (!bedside.tick([](const SensorFrame&) { return ActuatorCommand::safe(); })) {
      return stepStopped(bedside, procedure, "after");
    }
  }
  return procedure;
}

// The step response recorded and identified into `result` (the set-up's step, and a re-identification
// between trials).
Result<bool> identifyShoulder(HeadlessBedside& bedside, SetupResult& result,
                              const SimulatedSetupOptions& options) {
  auto step = recordStep(bedside, muscle(result.stimulation, Muscle::DeltoidMedial), options);
  if (!step) {
    return Error{step.error()};
  }
  result.step_charges = step->charges();
  result.step_angles = step->angles();
  auto identified = step->identify();
  if (!identified) {
    return Error{"shoulder identification: " + identified.error()};
  }
  result.shoulder = *identified;
  return true;
}

Result<JointArray> teach(HeadlessBedside& bedside, const char* what, const JointArray& pose,
                         const SimulatedSetupOptions& options) {
  announce(options, std::string("teach ") + what, bedside);
  if (!bedside.placeArm(pose, options.guide_speed_rad_s)) {
    const std::string reason = bedside.faultReason();
    return Error{std::string("the therapist could not place the arm for teach-in (") + what + ": " +
                 (reason.empty() ? "the arm did not settle at the pose" : "safety stop: " + reason) + ")"};
  }
  // The second averaged with the brakes locked and the hands off is also the holding check: a pose whose
  // locked joint slides is not taught, and the arm is not left to slide on.
  setup::TeachRecording recording;
  recording.start();
  while (recording.state() == setup::TeachRecording::State::Recording) {
    const bool running = bedside.tick([&](const SensorFrame& frame) {
      recording.step(frame);
      return ActuatorCommand::safe();
    });
    if (!running) {
      return safetyStop(bedside, "during teach-in");
    }
  }
  if (recording.state() == setup::TeachRecording::State::Slid) {
    // The therapist takes the arm again and carries it to rest, keeping hold of it: the set-up ends.
    bedside.placeArm(options.rest, options.guide_speed_rad_s, 20.0, false);
    return Error{"teach-in: " +
                 setup::teachCannotHoldMessage(what, recording.slidJoint(), recording.slid_rad())};
  }
  const Eigen::Vector3d mean = recording.meanAngles();
  return JointArray{mean[0], mean[1], mean[2]};
}

}  // namespace

SafetyLimits setupSafetyLimits(double maxCharge_uC) {
  SafetyLimits limits;
  const JointLimits joints;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    limits.angle_min[j] = joints.lower[static_cast<Eigen::Index>(j)] - 5 * kDeg;
    limits.angle_max[j] = joints.upper[static_cast<Eigen::Index>(j)] + 5 * kDeg;
  }
  limits.max_charge_uC.fill(maxCharge_uC);
  return limits;
}

SafetyLimits setupSafetyLimits(const StimulationCalibration& stimulation) {
  SafetyLimits limits = setupSafetyLimits(0.0);
  for (Muscle m : kAllMuscles) {
    limits.max_charge_uC[index(m)] = muscle(stimulation, m).max_uC;
  }
  return limits;
}

Result<SetupResult> runSimulatedSetup(const Backends& backends, const SimulatedSetupOptions& options) {
  if (!HeadlessBedside::usable(backends) || !backends.cues) {
    return Error{
        "the headless set-up plays the therapist and needs a simulated patient (clock, hands and "
        "cues); '" +
        backends.description + "' has none"};
  }
  SetupResult result;
  HeadlessBedside bedside(backends, setupSafetyLimits(40.0));

  auto thresholds = findThresholds(bedside, *backends.cues, options);
  if (!thresholds) {
    return Error{thresholds.error()};
  }
  result.stimulation = *thresholds;
  bedside.setLimits(setupSafetyLimits(result.stimulation));

  auto kinematics = calibratePoses(bedside, options, result.poses);
  if (!kinematics) {
    return Error{"kinematic calibration: " + kinematics.error()};
  }
  result.kinematics = *kinematics;

  if (auto shoulder = identifyShoulder(bedside, result, options); !shoulder) {
    return Error{shoulder.error()};
  }

  auto mouth = teach(bedside, "mouth", options.mouth, options);
  auto rest = teach(bedside, "rest", options.rest, options);
  if (!mouth || !rest) {
    return Error{!mouth ? mouth.error() : rest.error()};
  }
  result.mouth = *mouth;
  result.rest = *rest;
  result.duration_s = bedside.time();
  return result;
}

Result<bool> reidentifyShoulder(const Backends& backends, SetupResult& setup,
                                const SimulatedSetupOptions& options) {
  if (!HeadlessBedside::usable(backends)) {
    return Error{"identifying the shoulder again needs a simulated patient (clock and hands); '" +
                 backends.description + "' has none"};
  }
  SetupResult next = setup;
  HeadlessBedside bedside(backends, setupSafetyLimits(setup.stimulation));
  if (auto shoulder = identifyShoulder(bedside, next, options); !shoulder) {
    return Error{shoulder.error()};
  }
  // The arm goes back to the taught rest pose, where the next trial expects it.
  if (!bedside.placeArm(setup.rest, options.guide_speed_rad_s)) {
    return Error{"the therapist could not place the arm at rest after the step response"};
  }
  setup = next;
  return true;
}

}  // namespace reachstim::bedside
