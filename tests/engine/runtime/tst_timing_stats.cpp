// TimingStats: histogram percentiles from known latencies, overflow, overruns, and consistent
// snapshots while another thread writes.
#include "engine/runtime/timing_stats.h"

#include <QtTest>

#include <atomic>
#include <memory>
#include <thread>

using reachstim::TimingSnapshot;
using reachstim::TimingStats;

class TstTimingStats : public QObject {
  Q_OBJECT

 private slots:
  void emptyStatsAreZero() {
    auto stats = std::make_unique<TimingStats>();
    const TimingSnapshot s = stats->snapshot();
    QCOMPARE(s.ticks, std::uint64_t(0));
    QCOMPARE(s.latency_max_us, 0.0);
  }

  void percentilesFromKnownLatencies() {
    auto stats = std::make_unique<TimingStats>();
    for (int us = 1; us <= 100; ++us) {  // 1..100 us, each once, plus a sub-us remainder
      stats->recordTick(us * 1000 + 300, 2000);
    }
    const TimingSnapshot s = stats->snapshot();
    QCOMPARE(s.ticks, std::uint64_t(100));
    QCOMPARE(s.latency_p50_us, 50.0);  // 50th of 100 values, reported as its 1 us bin
    QCOMPARE(s.latency_p99_us, 99.0);
    QCOMPARE(s.latency_min_us, 1.3);
    QCOMPARE(s.latency_max_us, 100.3);
    QCOMPARE(s.latency_mean_us, 50.8);
    QCOMPARE(s.exec_mean_us, 2.0);
    QCOMPARE(s.latency_overflow, std::uint64_t(0));
  }

  void lateWakeUpsGoToOverflowButKeepTheExactMaximum() {
    auto stats = std::make_unique<TimingStats>();
    for (int i = 0; i < 98; ++i) {
      stats->recordTick(10'000, 0);  // 10 us
    }
    stats->recordTick(25'000'000, 0);  // 25 ms, beyond the 10 ms histogram
    stats->recordTick(-500, 0);        // clock granularity: counts as 0
    const TimingSnapshot s = stats->snapshot();
    QCOMPARE(s.latency_overflow, std::uint64_t(1));
    QCOMPARE(s.latency_max_us, 25'000.0);
    QCOMPARE(s.latency_min_us, 0.0);
    QCOMPARE(s.latency_p50_us, 10.0);
    QCOMPARE(s.latency_p99_us, 10.0);  // rank 99 of 100 is still a 10 us sample
    stats->recordTick(25'000'000, 0);
    QCOMPARE(stats->snapshot().latency_p99_us, 25'000.0);  // rank 100 of 101 is in overflow
  }

  void overrunsAndReset() {
    auto stats = std::make_unique<TimingStats>();
    stats->recordTick(1000, 0);
    stats->recordOverrun(2);
    stats->recordOverrun(1);
    TimingSnapshot s = stats->snapshot();
    QCOMPARE(s.overruns, std::uint64_t(2));
    QCOMPARE(s.skipped_periods, std::uint64_t(3));
    stats->reset();
    s = stats->snapshot();
    QCOMPARE(s.ticks, std::uint64_t(0));
    QCOMPARE(s.overruns, std::uint64_t(0));
    stats->recordTick(7000, 0);
    QCOMPARE(stats->snapshot().latency_p50_us, 7.0);
  }

  void snapshotsAreConsistentWhileWriting() {
    auto stats = std::make_unique<TimingStats>();
    std::atomic<bool> stop{false};
    std::atomic<bool> writing{false};
    std::thread writer([&] {
      while (!stop.load(std::memory_order_relaxed)) {
        stats->recordTick(5000, 3000);  // every sample identical: any torn read shows up
        writing.store(true, std::memory_order_release);
        std::this_thread::sleep_for(std::chrono::microseconds(20));  // paces it, as a real loop is
      }
    });
    // On a loaded machine the writer may start late: snapshots taken before its first tick test nothing.
    while (!writing.load(std::memory_order_acquire)) {
      std::this_thread::yield();
    }
    // Reads until at least 2000 snapshots were taken and the writer ticked 500 times meanwhile, so the
    // reads raced real writes (on a loaded machine the writer may stall: the deadline says so, never a pass).
    bool consistent = true;
    int snapshots = 0;
    std::uint64_t firstTicks = 0, lastTicks = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (consistent && (snapshots < 2000 || lastTicks - firstTicks < 500) &&
           std::chrono::steady_clock::now() < deadline) {
      const TimingSnapshot s = stats->snapshot();
      consistent = s.ticks > 0 && s.latency_mean_us == 5.0 && s.exec_mean_us == 3.0 &&
                   s.latency_p99_us == 5.0 && s.latency_max_us == 5.0;
      firstTicks = snapshots == 0 ? s.ticks : firstTicks;
      lastTicks = s.ticks;
      ++snapshots;
    }
    stop.store(true);
    writer.join();
    QVERIFY2(consistent, qPrintable(QString("snapshot %1 is torn or empty").arg(snapshots)));
    QVERIFY2(snapshots >= 2000 && lastTicks - firstTicks >= 500,
             qPrintable(QString("%1 snapshots while the writer ticked %2 times")
                            .arg(snapshots)
                            .arg(lastTicks - firstTicks)));
  }
};

QTEST_GUILESS_MAIN(TstTimingStats)
#include "tst_timing_stats.moc"
