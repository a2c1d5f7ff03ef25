#pragma once
// The bedside's composition root on the GUI side: it owns the backends (devices), the emergency-stop flag,
// the ActivityLoop and the runner that ticks it on a worker thread -- the RealtimeRunner at 25 Hz of wall
// time (what a clinic sees), or the FastRunner on a virtual clock faster than real time (demonstrations,
// tests) -- and the current engine activity.
//
// Wiring (nothing here blocks on the tick, and the tick never waits for the GUI):
//   GUI -> tick   start(): the next activity through ActivityLoop's atomic hand-over slot;
//                 commands: Activity::post() into the activity's CommandMailbox;
//                 emergencyStop(): EmergencyStop::raise(), which stops the stimulator and locks the
//                 brakes from the GUI thread at once (the reactions SupervisedStep registered), and is
//                 polled by the supervisor at the start of every tick, which latches in the tick running
//                 now or the next one (<= 40 ms).
//   tick -> GUI   per-activity SPSC queues (telemetry, events) and a LatestValue status box, drained in
//                 batches by one ~30 Hz QTimer here, which appends them to the activity's log and emits
//                 one signal per kind and pass. No queued signal ever leaves the tick thread.
//
// Threads: GUI thread only (every method and signal); any thread may raise emergencyStopFlag() itself.

#include "app/bedside/activity.h"
#include "app/bedside/activity_loop.h"
#include "app/bedside/backends.h"
#include "app/bedside/live_fault_drill.h"
#include "app/settings/app_settings.h"
#include "engine/runtime/fast_runner.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/safety/emergency_stop.h"

#include <QDate>
#include <QObject>
#include <QString>

#include <memory>
#include <vector>

class QTimer;

namespace reachstim::gui {

struct BedsideOptions {
  QString subject = "S1";  // the virtual patient preset the backend was made for (shown in the header)
  std::uint64_t seed = 1;  // its noise (the backend's); also the default object placement of trials
  settings::RunMode mode = settings::RunMode::RealTime;
  double fast_factor = 20.0;  // fast mode: times faster than real time (<= 0: as fast as possible)
  QString database;           // the SQLite file trials are recorded into (empty: nothing is recorded)
};

class BedsideController : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDrainIntervalMs = 33;  // ~30 Hz (STYLE.md item 7)

  // GUI thread. Takes the devices (backends::makeBackends); ok() says whether they are usable.
  BedsideController(bedside::Backends backends, const BedsideOptions& options, QObject* parent = nullptr);
  // GUI thread. Stops the runner (joins the worker: at most one tick) before anything it uses goes.
  ~BedsideController() override;

  // GUI thread.
  bool ok() const { return loop_ != nullptr; }
  QString error() const { return error_; }
  const BedsideOptions& options() const { return options_; }
  bool realTime() const { return options_.mode == settings::RunMode::RealTime; }
  // GUI thread, only to construct activities (their constructors keep the pointers); every other use of
  // the devices belongs to the tick thread once the runner runs.
  const bedside::Backends& backends() const { return backends_; }
  EmergencyStop& emergencyStopFlag() { return emergencyStop_; }

  // GUI thread. Makes `activity` current now (commands posted to it wait in its mailbox) and hands it to
  // the tick, which runs it from its next tick on -- or, while an earlier hand-over is still in flight,
  // from the drain pass after that. The first activity starts the runner.
  void start(std::shared_ptr<bedside::Activity> activity);
  // GUI thread. The activity last started (it may not have run its first tick yet); null before any.
  const std::shared_ptr<bedside::Activity>& current() const { return current_; }
  // GUI thread. Whether the runner has started (the first activity).
  bool running() const;
  // GUI thread. "" when the runner got what it asked for; otherwise why not (e.g. no SCHED_FIFO).
  QString runnerWarning() const { return runnerWarning_; }

  // GUI thread; never blocks. Raises the stop and returns how many ticks the current activity had started
  // at that moment: its ticks from that index on are guaranteed to see the stop. (Other threads, e.g. a UDP
  // receiver, raise emergencyStopFlag() directly.)
  std::uint64_t emergencyStop(EStopSource source);
  // Any thread.
  bool emergencyStopRaised() const { return emergencyStop_.raised(); }
  // GUI thread. The therapist's explicit reset of the safe state, carried out by the next tick.
  void therapistReset();

  // GUI thread. A session of `date` started, after `earlierSessions` of the same patient: a virtual
  // patient becomes that day's (electrodes placed again, the day's fatigue, training); false when the
  // backend has no such day (hardware: the person is simply there).
  bool beginSessionDay(const QDate& date, int earlierSessions);
  // GUI thread. Whether the backend can break itself on request (the virtual patient's FaultDrill), for
  // the training menu; hardware cannot.
  bool faultDrillAvailable() const { return drill_ != nullptr; }
  // GUI thread. Arms a fault drill "KIND@DELAY" (the faults of `reachstim-cli trial --fault`, parsed by
  // the same parser; DELAY in s from the next tick that runs an activity, 0 = that tick). An error says
  // why it was refused.
  Result<FaultSpec> armFault(const QString& text);
  // GUI thread. Repairs every drilled device and drops the faults not injected yet (by the next tick).
  void repairFaults();

  // GUI thread. One drain pass now (the timer runs one every kDrainIntervalMs).
  void drain();

 signals:
  // GUI thread. A new activity was handed to the tick.
  void activityStarted(bedside::ActivityKind kind);
  // GUI thread. New records in current()->log().telemetry / .events, [first, first + count).
  void telemetryAppended(int first, int count);
  void eventsAppended(int first, int count);
  // GUI thread. current()->log().status changed.
  void statusChanged();
  // GUI thread. After each drain pass (others drain their own extra queues then).
  void drained();
  // GUI thread. emergencyStop() was called.
  void emergencyStopRequested(EStopSource source);
  // GUI thread. The tick injected an armed fault (its text without the time, "brake_open:theta_u"); when
  // several went in since the last drain pass, the last of them and how many.
  void faultInjected(const QString& fault, int count);

 private:
  void startRunner();
  void drainInto(bedside::Activity& activity, bool emitSignals);

  BedsideOptions options_;
  QString error_;
  QString runnerWarning_;
  bedside::Backends backends_;
  EmergencyStop emergencyStop_;
  std::unique_ptr<bedside::LiveFaultDrill> drill_;  // only with a FaultDrill; used by the loop's tick
  std::uint64_t drillReported_ = 0;                 // injected faults already signalled
  std::unique_ptr<bedside::ActivityLoop> loop_;
  std::shared_ptr<bedside::Activity> current_;
  std::shared_ptr<bedside::Activity> waiting_;  // to be handed over once the slot is free
  std::vector<std::shared_ptr<bedside::Activity>>
      retiring_;  // handed over before current_, maybe still ticking
  std::unique_ptr<RealtimeRunner> realtime_;
  std::unique_ptr<FastRunner> fast_;
  QTimer* timer_ = nullptr;
};

}  // namespace reachstim::gui
