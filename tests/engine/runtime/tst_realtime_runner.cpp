// RealtimeRunner: ticks on a real thread with consecutive indices, skips (never bursts) after an
// overrun, reports refused real-time scheduling, stops cleanly. No timing assertions: only
// properties that hold on any machine (an absolute sleep never wakes before its deadline).
#include "engine/runtime/realtime_runner.h"

#include <QtTest>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>

using reachstim::RealtimeOptions;
using reachstim::RealtimeRunner;
using reachstim::TickContext;
using reachstim::TickHandler;

namespace {

constexpr double kPeriod = 0.005;  // 5 ms keeps the test short

// Records the first contexts it sees; can be told to sleep through one tick to force an overrun.
class RecordingHandler : public TickHandler {
 public:
  static constexpr std::size_t kMax = 256;
  std::array<TickContext, kMax> seen{};
  std::atomic<std::size_t> count{0};
  std::uint64_t sleepOnIndex = ~std::uint64_t(0);

  void tick(const TickContext& context) noexcept override {
    const std::size_t n = count.load(std::memory_order_relaxed);
    if (n < kMax) {
      seen[n] = context;
    }
    if (context.index == sleepOnIndex) {
      std::this_thread::sleep_for(std::chrono::milliseconds(12));  // > 2 periods
    }
    count.store(n + 1, std::memory_order_release);
  }
};

RealtimeOptions fastOptions() {
  RealtimeOptions o;
  o.period_s = kPeriod;
  o.request_fifo = false;  // most tests do not need real-time priority
  return o;
}

}  // namespace

class TstRealtimeRunner : public QObject {
  Q_OBJECT

 private slots:
  void runsTwentyTicksWithConsecutiveIndicesAndStops() {
    RecordingHandler handler;
    RealtimeRunner runner(fastOptions());
    QVERIFY(!runner.running());
    auto started = runner.start(handler);
    QVERIFY2(started.ok(), started.error().c_str());
    QVERIFY(runner.running());
    QTRY_VERIFY_WITH_TIMEOUT(handler.count.load() >= 20, 10000);
    runner.stop();
    QVERIFY(!runner.running());
    const std::size_t n = handler.count.load();
    QCOMPARE(runner.stats().snapshot().ticks, std::uint64_t(n));
    for (std::size_t i = 0; i < std::min(n, RecordingHandler::kMax); ++i) {
      const TickContext& c = handler.seen[i];
      QCOMPARE(c.index, std::uint64_t(i));
      QVERIFY2(c.now_s >= c.scheduled_s - 1e-9, "an absolute sleep never returns before its deadline");
      const double periods = c.scheduled_s / kPeriod;
      QVERIFY(std::abs(periods - std::round(periods)) < 1e-6);  // deadlines are whole periods
      if (i > 0) {
        QVERIFY(c.scheduled_s > handler.seen[i - 1].scheduled_s);
      }
    }
    QCOMPARE(handler.seen[0].scheduled_s, 0.0);
    runner.stop();                      // a second stop is harmless
    QCOMPARE(handler.count.load(), n);  // and nothing ticks after stop()
  }

  void restartsAfterStopAndRefusesADoubleStart() {
    RecordingHandler first, second;
    RealtimeRunner runner(fastOptions());
    QVERIFY(runner.start(first).ok());
    QVERIFY(!runner.start(second).ok());  // already running
    QTRY_VERIFY_WITH_TIMEOUT(first.count.load() >= 3, 10000);
    runner.stop();
    QVERIFY(runner.start(second).ok());
    QTRY_VERIFY_WITH_TIMEOUT(second.count.load() >= 3, 10000);
    runner.stop();
    QCOMPARE(second.seen[0].index, std::uint64_t(0));  // a new run starts at tick 0
  }

  void rejectsABadPeriod() {
    RecordingHandler handler;
    for (double period : {0.0, -0.04, std::nan("")}) {
      RealtimeOptions o = fastOptions();
      o.period_s = period;
      RealtimeRunner runner(o);
      QVERIFY(!runner.start(handler).ok());
      QVERIFY(!runner.running());
    }
    QCOMPARE(handler.count.load(), std::size_t(0));
  }

  void overrunIsFlaggedAndSkippedNotBursted() {
    RecordingHandler handler;
    handler.sleepOnIndex = 2;  // finishes > 2 periods after its deadline
    RealtimeRunner runner(fastOptions());
    QVERIFY(runner.start(handler).ok());
    QTRY_VERIFY_WITH_TIMEOUT(handler.count.load() >= 6, 10000);
    runner.stop();
    const TickContext& slow = handler.seen[2];
    const TickContext& after = handler.seen[3];
    QCOMPARE(after.index, std::uint64_t(3));  // indices stay consecutive ...
    QVERIFY(after.overrun);                   // ... the next tick knows ...
    // ... and the missed deadlines were skipped: at least 3 periods later, not the very next one.
    QVERIFY(after.scheduled_s - slow.scheduled_s >= 3 * kPeriod - 1e-9);
    const auto stats = runner.stats().snapshot();
    QVERIFY(stats.overruns >= 1);
    QVERIFY(stats.skipped_periods >= 2);
  }

  void refusedRealtimeGivesAWarningAndKeepsTicking() {
    RecordingHandler handler;
    RealtimeOptions o = fastOptions();
    o.request_fifo = true;
    o.priority = 100;  // outside SCHED_FIFO's 1..99: EINVAL even for root, so this is deterministic
    RealtimeRunner runner(o);
    QVERIFY(runner.start(handler).ok());
    QVERIFY(!runner.realtimeGranted());
    const QString warning = QString::fromUtf8(runner.schedulingWarning());
    QVERIFY2(warning.contains("SCHED_FIFO") && warning.contains("100"), qPrintable(warning));
    QTRY_VERIFY_WITH_TIMEOUT(handler.count.load() >= 3, 10000);
    runner.stop();
  }

  void notRequestingRealtimeIsAlsoReported() {
    RecordingHandler handler;
    RealtimeRunner runner(fastOptions());
    QVERIFY(runner.start(handler).ok());
    QVERIFY(!runner.realtimeGranted());
    QVERIFY(QString::fromUtf8(runner.schedulingWarning()).contains("not requested"));
    runner.stop();
  }

  void validPriorityIsEitherGrantedOrExplained() {
    RecordingHandler handler;
    RealtimeOptions o = fastOptions();
    o.request_fifo = true;
    o.priority = 10;
    RealtimeRunner runner(o);
    QVERIFY(runner.start(handler).ok());
    const bool warned = runner.schedulingWarning()[0] != '\0';
    QVERIFY2(runner.realtimeGranted() != warned, runner.schedulingWarning());  // root: granted
    QTRY_VERIFY_WITH_TIMEOUT(handler.count.load() >= 3, 10000);
    runner.stop();
  }

  void destructorStopsARunningLoop() {
    RecordingHandler handler;
    {
      RealtimeRunner runner(fastOptions());
      QVERIFY(runner.start(handler).ok());
      QTRY_VERIFY_WITH_TIMEOUT(handler.count.load() >= 2, 10000);
    }
    const std::size_t n = handler.count.load();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    QCOMPARE(handler.count.load(), n);
  }
};

QTEST_GUILESS_MAIN(TstRealtimeRunner)
#include "tst_realtime_runner.moc"
