// The real-time tick path allocates nothing: this executable replaces the global operator
// new/delete with versions that count calls made on the real-time thread (flagged by a
// thread_local set inside the first tick). The handler does what a real tick does -- drains the
// command mailbox, runs the safety supervisor, publishes TelemetryRecord and Event into SPSC
// queues -- while the consumer stalls, so the queues fill and the runner must keep ticking. On a loaded
// machine (or without SCHED_FIFO) ticks overrun, and their Overrun events may fill the event queue before
// the emergency stop's event arrives, so the tick also keeps the stop's event aside; nothing here depends on
// how many overruns there were or when.
#include "engine/common/telemetry.h"
#include "engine/common/tick_io.h"
#include "engine/runtime/command_mailbox.h"
#include "engine/runtime/realtime_runner.h"
#include "engine/runtime/spsc_queue.h"
#include "engine/safety/supervisor.h"

#include "tests/support/replace_operator_new.h"  // the operators, over allocate() and release()

#include <QtTest>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

namespace {

thread_local bool t_countHere = false;
std::atomic<long> g_rtAllocations{0};
std::atomic<long> g_rtFrees{0};
int* volatile g_escape = nullptr;

void* allocate(std::size_t size, std::size_t alignment) {
  if (t_countHere) {
    g_rtAllocations.fetch_add(1, std::memory_order_relaxed);
  }
  return reachstim::testing::rawAllocate(size, alignment);
}

void release(void* p) noexcept {
  if (p != nullptr && t_countHere) {
    g_rtFrees.fetch_add(1, std::memory_order_relaxed);
  }
  std::free(p);
}

}  // namespace

using namespace reachstim;

namespace {

SafetyLimits wideLimits() {
  SafetyLimits l;
  l.max_charge_uC = {30, 30, 30, 30};
  l.angle_min = {-2, -2, -2};
  l.angle_max = {2, 2, 2};
  l.max_consecutive_overruns = 1000;  // a noisy CI machine must not turn this test into a fault test
  return l;
}

// A stand-in for the real tick: same shape, trivial control law.
class PublishingTick : public TickHandler {
 public:
  PublishingTick(EmergencyStop& estop, CommandMailbox<16>& mailbox)
      : supervisor(wideLimits(), estop), mailbox_(mailbox) {}

  void tick(const TickContext& context) noexcept override {
    t_countHere = true;  // from here on, every allocation on this thread is counted
    Command commands[16];
    const std::size_t n = mailbox_.drain(commands, 16);
    for (std::size_t i = 0; i < n; ++i) {
      if (commands[i].is(CommandKind::TherapistReset)) {
        supervisor.therapistReset();
      }
    }
    SensorFrame frame;
    frame.time_s = context.now_s;
    frame.angles = {0.1, 0.2, 0.3};
    frame.angles_valid = true;
    frame.stimulator_ack = true;
    // Brakes that hold what the last tick told them (this stand-in has no device to lag): without it the
    // supervisor's brake check fires once 0.2 s of wall time has passed, which a loaded machine reaches
    // before the test's emergency stop.
    frame.brakes_locked = lastBrakes_;
    ActuatorCommand proposed;
    proposed.charge_uC = {5, 0, 0, 12};
    proposed.brakes_lock = {false, true, true};
    Event event;
    const ActuatorCommand applied = supervisor.supervise(frame, proposed, context, &event);
    lastBrakes_ = applied.brakes_lock;
    TelemetryRecord record;
    record.time_s = context.now_s;
    record.angles = frame.angles;
    record.charge_uC = applied.charge_uC;
    record.brakes_locked = applied.brakes_lock;
    telemetry->tryPush(record);
    if (hasEvent(event)) {
      events->tryPush(event);  // refused once the queue is full: nobody consumes
      eventsSeen.fetch_add(1, std::memory_order_relaxed);
      if (event.kind == EventKind::EmergencyStop) {
        if (stopsSeen.load(std::memory_order_relaxed) == 0) {
          stop = event;
        }
        stopsSeen.fetch_add(1, std::memory_order_relaxed);
      }
    }
    ticks.fetch_add(1, std::memory_order_release);
  }

  SafetySupervisor supervisor;
  std::unique_ptr<SpscQueue<TelemetryRecord, 16>> telemetry =
      std::make_unique<SpscQueue<TelemetryRecord, 16>>();
  std::unique_ptr<SpscQueue<Event, 4>> events = std::make_unique<SpscQueue<Event, 4>>();
  std::atomic<long> ticks{0};
  std::atomic<long> eventsSeen{0};
  Event stop;  // the first emergency-stop event (read after the runner's thread is joined)
  std::atomic<int> stopsSeen{0};

 private:
  CommandMailbox<16>& mailbox_;
  BrakeArray lastBrakes_{true, true, true};  // every brake locked before the first tick
};

}  // namespace

class TstRunnerAllocations : public QObject {
  Q_OBJECT

 private slots:
  void theCounterCountsFlaggedThreadsOnly() {  // so the zero below means something
    const long before = g_rtAllocations.load();
    const long freedBefore = g_rtFrees.load();
    t_countHere = true;
    g_escape = new int(7);  // through a volatile global, so the compiler cannot elide the pair
    delete g_escape;
    t_countHere = false;
    g_escape = new int(8);
    delete g_escape;
    QCOMPARE(g_rtAllocations.load() - before, 1L);
    QCOMPARE(g_rtFrees.load() - freedBefore, 1L);
  }

  void tickPathAllocatesNothingAndSurvivesAStalledConsumer() {
    EmergencyStop estop;
    CommandMailbox<16> mailbox;
    PublishingTick tick(estop, mailbox);
    RealtimeOptions options;
    options.period_s = 0.002;
    options.request_fifo = true;  // the real configuration; falls back with a warning if refused
    options.priority = 50;
    RealtimeRunner runner(options);
    const long allocationsBefore = g_rtAllocations.load();
    const long freesBefore = g_rtFrees.load();
    QVERIFY(runner.start(tick).ok());

    QTRY_VERIFY_WITH_TIMEOUT(tick.ticks.load() >= 20, 20000);
    estop.raise(EStopSource::Keyboard);  // from this (non-RT) thread, at any moment
    QTRY_VERIFY_WITH_TIMEOUT(tick.supervisor.latched(), 20000);
    QVERIFY(mailbox.post(Command::of(CommandKind::TherapistReset)));
    QTRY_VERIFY_WITH_TIMEOUT(!tick.supervisor.latched(), 20000);
    const long resetAt = tick.ticks.load();
    QTRY_VERIFY_WITH_TIMEOUT(tick.ticks.load() >= resetAt + 20, 20000);
    // Read before stop(): when the loop returns, std::thread frees its own state on that thread,
    // which is thread teardown, not the tick path.
    const long allocations = g_rtAllocations.load() - allocationsBefore;
    const long frees = g_rtFrees.load() - freesBefore;
    runner.stop();

    QCOMPARE(allocations, 0L);
    QCOMPARE(frees, 0L);
    // Nobody consumed: the ring holds 16 records and every other push was refused and counted.
    const long ticks = tick.ticks.load();
    QCOMPARE(long(tick.telemetry->sizeApprox()), 16L);
    QCOMPARE(long(tick.telemetry->dropped()), ticks - 16);
    // The stop was seen in the tick, once, from the keyboard.
    QCOMPARE(tick.stopsSeen.load(), 1);
    QVERIFY2(QByteArray(tick.stop.detail.data()).contains("keyboard"), tick.stop.detail.data());
    // The events queue, as full as the machine's overruns made it: only the stop and overruns (the wide
    // limits leave no fault), the queued ones in order, every refused one counted.
    long queued = 0;
    double previous = -1.0;
    for (Event e; tick.events->tryPop(e); ++queued) {
      QVERIFY2(e.kind == EventKind::EmergencyStop || e.kind == EventKind::Overrun, e.detail.data());
      QVERIFY(e.time_s > previous);
      previous = e.time_s;
    }
    QCOMPARE(long(tick.events->dropped()), tick.eventsSeen.load() - queued);
  }
};

QTEST_GUILESS_MAIN(TstRunnerAllocations)
#include "tst_runner_allocations.moc"
