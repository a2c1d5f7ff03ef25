// VirtualClockRunner: the same handler interface, time = index * period, no threads.
#include "engine/runtime/virtual_clock_runner.h"

#include <QtTest>

#include <vector>

using reachstim::TickContext;
using reachstim::TickHandler;
using reachstim::VirtualClockRunner;

namespace {

class Recorder : public TickHandler {
 public:
  std::vector<TickContext> seen;
  void tick(const TickContext& context) noexcept override { seen.push_back(context); }
};

}  // namespace

class TstVirtualClockRunner : public QObject {
  Q_OBJECT

 private slots:
  void drivesNTicksOnVirtualTime() {
    auto created = VirtualClockRunner::create(0.04);
    QVERIFY(created.ok());
    VirtualClockRunner& runner = created.value();
    Recorder r;
    r.seen.reserve(2000);
    QCOMPARE(runner.run(r, 1500), std::uint64_t(1500));  // one minute of trial in no time
    QCOMPARE(r.seen.size(), std::size_t(1500));
    // Time is index * period, bit for bit. QCOMPARE's relative 1e-12 could not tell a running sum from it
    // (after 1500 additions of 0.04 it is 1.1e-12 s off, 2e-14 relative), so this compares exactly, and
    // checks that a running sum does differ, i.e. that the comparison would catch one.
    double sum = 0.0;
    int sumDiffers = 0;
    for (std::size_t i = 0; i < r.seen.size(); ++i) {
      QCOMPARE(r.seen[i].index, std::uint64_t(i));
      QVERIFY2(r.seen[i].scheduled_s == double(i) * 0.04,
               qPrintable(QString("tick %1 at %2 s").arg(i).arg(r.seen[i].scheduled_s, 0, 'g', 17)));
      QVERIFY(r.seen[i].now_s == r.seen[i].scheduled_s);
      QVERIFY(!r.seen[i].overrun);
      sumDiffers += sum != double(i) * 0.04 ? 1 : 0;
      sum += 0.04;
    }
    QVERIFY2(sumDiffers > 100, qPrintable(QString("a running sum differs at %1 ticks").arg(sumDiffers)));
    QVERIFY(runner.now_s() == 1500 * 0.04);
  }

  void continuesAcrossCallsAndResets() {
    VirtualClockRunner runner;  // default: 40 ms
    Recorder r;
    runner.run(r, 3);
    runner.run(r, 2);
    QCOMPARE(r.seen.back().index, std::uint64_t(4));
    QCOMPARE(r.seen.back().now_s, 4 * 0.04);
    runner.reset();
    runner.run(r, 1);
    QCOMPARE(r.seen.back().index, std::uint64_t(0));
    QCOMPARE(runner.ticks(), std::uint64_t(1));
  }

  void runUntilStopsOnThePredicateOrTheCap() {
    auto created = VirtualClockRunner::create(0.01);
    QVERIFY(created.ok());
    VirtualClockRunner& runner = created.value();
    Recorder r;
    const auto n = runner.runUntil(r, [](const TickContext& c) { return c.now_s >= 0.05 - 1e-12; });
    QCOMPARE(n, std::uint64_t(6));  // ticks at 0, 10, ..., 50 ms
    QCOMPARE(r.seen.back().index, std::uint64_t(5));
    const auto capped = runner.runUntil(
        r, [](const TickContext&) { return false; }, 10);
    QCOMPARE(capped, std::uint64_t(10));
    QCOMPARE(r.seen.size(), std::size_t(16));
  }

  void injectedOverrunReachesExactlyTheNextTick() {
    VirtualClockRunner runner;
    Recorder r;
    runner.run(r, 2);
    runner.markNextTickOverrun();
    runner.run(r, 2);
    QVERIFY(!r.seen[1].overrun);
    QVERIFY(r.seen[2].overrun);
    QVERIFY(!r.seen[3].overrun);
  }

  void rejectsABadPeriod() {
    QVERIFY(!VirtualClockRunner::create(0.0).ok());
    QVERIFY(!VirtualClockRunner::create(-1.0).ok());
    QVERIFY(!VirtualClockRunner::create(std::nan("")).ok());
    QVERIFY(!VirtualClockRunner::create(std::numeric_limits<double>::infinity()).ok());
  }
};

QTEST_GUILESS_MAIN(TstVirtualClockRunner)
#include "tst_virtual_clock_runner.moc"
