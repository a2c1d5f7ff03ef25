#pragma once
// The tick of a running task (ARCHITECTURE.md "One tick"), one SupervisedStep: read the exoskeleton and
// tracker, let the task state machine hand movement commands to the sequential mover, step the mover, pass
// its command through the safety supervisor, write charges and brakes, publish telemetry, events and
// per-movement results through fixed-size queues. The same object runs under the RealtimeRunner (25 Hz wall
// clock) and the VirtualClockRunner (headless trials, tests).
//
// Threads: the constructor, load() and the queue consumers run outside the tick; tick() runs on the tick
// thread; post() and the atomic state queries may be called from any thread.

#include "app/bedside/supervised_step.h"
#include "devices/interfaces/exoskeleton.h"
#include "devices/interfaces/hand_tracker.h"
#include "devices/interfaces/stimulator.h"
#include "engine/kinematics/kinematic_params.h"
#include "engine/motion/fatigue_watch.h"
#include "engine/motion/sequential_mover.h"
#include "engine/motion/tracker_correction.h"
#include "engine/runtime/command_mailbox.h"
#include "engine/runtime/spsc_queue.h"
#include "engine/runtime/tick_handler.h"
#include "engine/tasks/task_state_machine.h"
#include "engine/trials/trial_record.h"

#include <atomic>

namespace reachstim::bedside {

// Commands the GUI, the gaze screen or the trial driver post into the tick.
enum class TaskCommand : std::uint16_t {
  Start = kFirstTaskCommand,  // the user selected START
  AnswerGo,
  AnswerStop,
  HandActionDone,
  Abort,
  SetObject,  // argument = objectSlot(name), values = position in the global frame
  MoveHand,   // values = hand target, global frame (the module link); only while no task runs
};

// One row of the per-movement report, fixed size so it can leave the tick through a queue.
struct MovementReport {
  int movement = -1;  // ordinal in the task (TaskStateMachine::movementName)
  double start_s = 0.0;
  double end_s = 0.0;
  double active_s = 0.0;
  std::array<double, 3> target_g{};  // plain arrays: queue items must be trivially copyable
  std::array<double, 3> exo_g{};
  std::array<double, 3> tracker_g{};
  bool tracker_valid = false;
  int slips = 0;
  int corrections = 0;
  motion::MovementOutcome outcome = motion::MovementOutcome::Reached;
};

// The report row as the trial record keeps it, named from the task. Any thread outside the tick; allocates.
trials::MovementResult toMovementResult(const MovementReport& report, std::string_view name);

struct ArmSystemSetup {
  KinematicParams kinematics;  // calibrated (the set-up's result)
  motion::MoverSetup mover;    // geometry, limits, stimulation bounds, shoulder design, config
  SafetyLimits safety;
  double shoulder_intensity_uC = 0.0;  // where the first activations start
  double elbow_intensity_uC = 0.0;
  // What earlier repetitions of the task taught the mover (movement_learning.h); empty for the first.
  motion::MovementLearning learning;
  // The fatigue watch (fatigue_watch.h): the identified shoulder model and its one-step error on the
  // step response it was identified from.
  identification::ArxModel shoulder_model;
  double shoulder_baseline_rad = 0.0;
  motion::FatigueWatchConfig fatigue;
  motion::FatigueBaseline fatigue_baseline;  // what the session's first repetitions needed
  double tracker_stale_s = 0.2;              // a tracker sample older than this is not used for a position
  // Beyond the paper: after a task movement's joints are placed, the tracker may correct the final joint
  // targets (tracker_correction.h); off for the paper's controller and with --no-tracker-correction.
  motion::TrackerCorrectionConfig tracker_correction;
  // Also publish into the recorder's own queues (ARCHITECTURE.md: the GUI and the recorder each have a
  // ring, so a slow display can never cost a recorded sample).
  bool recording = false;
};

class ArmSystem final : public TickHandler, private StepClient {
 public:
  static constexpr std::size_t kTelemetryCapacity = 4096;  // ~160 s at 25 Hz if nobody drains
  static constexpr std::size_t kEventCapacity = 512;
  static constexpr std::size_t kMovementCapacity = 64;
  static constexpr std::size_t kRecordCapacity = 8192;  // 5.5 min at 25 Hz: room for a long disk stall

  ArmSystem(Stimulator& stimulator, Exoskeleton& exoskeleton, HandTracker& tracker,
            EmergencyStop& emergencyStop, const ArmSystemSetup& setup);

  // Outside the tick, before the runner starts; allocates.
  Result<tasks::Valid> load(const tasks::TaskDefinition& task, const tasks::TaskContext& context);
  // Outside the tick, after load(): the slot a SetObject command addresses, -1 for unknown names.
  int objectSlot(std::string_view name) const;
  // Tick thread only; real-time safe.
  void tick(const TickContext& context) noexcept override;
  // Tick thread: while paused (the therapist's Pause) nothing is stimulated between movements, not even a
  // caught forearm's hold (SequentialMover::step); the running movement still finishes as it would.
  void setPaused(bool paused) noexcept { paused_ = paused; }

  // Any thread except the tick; false when the mailbox is full.
  bool post(TaskCommand command, int argument = -1, const Eigen::Vector3d& values = Eigen::Vector3d::Zero());

  // Any thread; real-time safe. Snapshots published by the tick.
  tasks::TaskState taskState() const { return taskState_.load(std::memory_order_acquire); }
  tasks::Question question() const { return question_.load(std::memory_order_acquire); }
  bool safetyLatched() const { return step_.latched(); }
  // The running movement's ordinal (TaskStateMachine::movementName), kLinkMovement for a MoveHand, -1.
  int currentMovement() const { return movement_.load(std::memory_order_acquire); }
  static constexpr int kLinkMovement = -2;
  // Tick thread only; real-time safe. Why the supervisor latched last ("" if it never did).
  const char* faultReason() const noexcept { return step_.faultReason(); }

  // Consumer side of the queues (one consumer thread each).
  SpscQueue<TelemetryRecord, kTelemetryCapacity>& telemetry() { return telemetry_; }
  SpscQueue<Event, kEventCapacity>& events() { return events_; }
  SpscQueue<MovementReport, kMovementCapacity>& movements() { return movements_; }
  // The recorder's rings (filled only with ArmSystemSetup::recording).
  SpscQueue<TelemetryRecord, kRecordCapacity>& recordTelemetry() { return recordTelemetry_; }
  SpscQueue<Event, kEventCapacity>& recordEvents() { return recordEvents_; }
  // The task machine's static information (names) is safe to read from any thread once loaded.
  const tasks::TaskStateMachine& task() const { return task_; }
  // Outside the tick, after the runner stopped: intensities to carry into the next trial.
  const motion::SequentialMover& mover() const { return mover_; }
  // Tick thread (a status read after the tick), or outside the tick after the runner stopped: the running
  // movement's own joint targets. A tracker correction sends the mover elsewhere so that the hand gets there.
  const JointArray& movementTargets() const { return movementTargets_; }
  // Outside the tick, after the runner stopped: the fatigue watch's baseline to carry into the next trial.
  const motion::FatigueWatch& fatigueWatch() const { return fatigue_; }

 private:
  // Tick thread; real-time safe. Into the display ring and, when recording, the recorder's.
  void publish(const Event& event);

  class EventForwarder final : public tasks::TaskEventSink {
   public:
    explicit EventForwarder(ArmSystem& system) : system_(system) {}
    void push(const Event& event) override { system_.publish(event); }

   private:
    ArmSystem& system_;
  };

  // The two halves of the tick around the supervised write (StepClient).
  ActuatorCommand decide(const SensorFrame& frame, const TickContext& context) noexcept override;
  void publish(const SupervisedOutput& output, TelemetryRecord& record,
               const TickContext& context) noexcept override;
  void applyCommands(double now_s);
  void startMovementIfDue(double now_s, const SensorFrame& frame);
  bool startHandMove(double now_s, const SensorFrame& frame);
  void finishMovement(double now_s, const SensorFrame& frame);
  bool closingByTracker(double now_s, const SensorFrame& frame);
  // A hand target moved by what earlier repetitions taught (movement_learning.h LearnedOffset); the
  // command itself otherwise.
  motion::MovementCommand placementOf(const motion::MovementCommand& command, int movement) const;
  void learnPlacement();
  void warnOfFatigue(double now_s, const motion::FatigueVerdict& verdict);
  Eigen::Vector3d handFromAngles(const JointArray& angles) const;

  ArmSystemSetup setup_;
  SupervisedStep step_;
  SpscQueue<TelemetryRecord, kTelemetryCapacity> telemetry_;
  SpscQueue<Event, kEventCapacity> events_;
  SpscQueue<MovementReport, kMovementCapacity> movements_;
  SpscQueue<TelemetryRecord, kRecordCapacity> recordTelemetry_;
  SpscQueue<Event, kEventCapacity> recordEvents_;
  EventForwarder forwarder_{*this};
  tasks::TaskStateMachine task_{forwarder_};
  motion::SequentialMover mover_;
  motion::FatigueWatch fatigue_;
  motion::TrackerCorrection correction_;
  CommandMailbox<64> mailbox_;

  std::vector<std::string> objectNames_;  // context.objects at load(), in slot order
  TrackerSample lastTracker_;
  motion::MoverTick moved_;  // this tick's mover output, from decide() to publish()
  MovementReport current_;
  bool movementRunning_ = false;
  bool paused_ = false;
  JointArray movementTargets_{};  // the mover's targets at the movement's start
  bool trackerWithin_ = false;    // the last tracker check of this movement saw the hand within its threshold
  bool handTarget_ = false;       // this movement is a hand target (a learned offset may place it)
  // Where the placement was aimed, relative to the target, by a correction of this movement.
  Eigen::Vector3d aimOffset_ = Eigen::Vector3d::Zero();
  bool aimCorrected_ = false;     // a tracker correction aimed this movement anew
  bool checkingTracker_ = false;  // the joints are placed; the tracker check of correction_ is gathering
  // What the movement's earlier placements (before a tracker correction) counted: the mover counts anew
  // at each start, the report counts the whole movement.
  double placedActive_s_ = 0.0;
  int placedSlips_ = 0;
  int placedCorrections_ = 0;
  // A placement that saturated or timed out stays the movement's outcome after a correction reached.
  motion::MovementOutcome placedOutcome_ = motion::MovementOutcome::Reached;
  bool handMovePending_ = false;  // a MoveHand waits for startMovementIfDue
  Eigen::Vector3d handTarget_g_{0, 0, 0};
  bool linkMovement_ = false;  // the running movement is a MoveHand, not a step of the task
  std::atomic<int> movement_{-1};
  std::atomic<tasks::TaskState> taskState_{tasks::TaskState::Unloaded};
  std::atomic<tasks::Question> question_{tasks::Question::None};
};

}  // namespace reachstim::bedside
