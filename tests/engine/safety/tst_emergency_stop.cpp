// The emergency stop's immediate path: reactions run on the raising thread inside raise(), the
// signal-handler raise sets the flag only, registration is idempotent and bounded, and a reaction
// registered while another thread raises is either run completely or not at all.
#include "engine/safety/emergency_stop.h"

#include <QtTest>

#include <atomic>
#include <thread>
#include <vector>

using namespace reachstim;

namespace {

struct Counter {
  std::atomic<int> calls{0};
  std::atomic<bool> sawFlag{true};
  EmergencyStop* stop = nullptr;
  std::thread::id thread;
};

void count(void* context) noexcept {
  auto* c = static_cast<Counter*>(context);
  c->sawFlag = c->sawFlag && c->stop->raised();  // the flag is set before any reaction runs
  c->thread = std::this_thread::get_id();
  c->calls.fetch_add(1);
}

}  // namespace

class TstEmergencyStop : public QObject {
  Q_OBJECT

 private slots:
  void reactionsRunOnTheRaisingThread() {
    EmergencyStop stop;
    Counter a, b;
    a.stop = b.stop = &stop;
    QVERIFY(stop.addReaction(&count, &a));
    QVERIFY(stop.addReaction(&count, &b));
    QVERIFY(stop.addReaction(&count, &a));  // the same pair again: ignored
    std::thread::id raiser;
    std::thread other([&] {
      raiser = std::this_thread::get_id();
      stop.raise(EStopSource::Udp);
    });
    other.join();
    QCOMPARE(a.calls.load(), 1);
    QCOMPARE(b.calls.load(), 1);
    QVERIFY(a.sawFlag && b.sawFlag);
    QVERIFY(a.thread == raiser);
    QVERIFY(stop.raisedBy(EStopSource::Udp));
    stop.raise(EStopSource::Button);  // every raise stops the devices again
    QCOMPARE(a.calls.load(), 2);
  }

  void signalHandlerRaiseSetsTheFlagOnly() {
    EmergencyStop stop;
    Counter a;
    a.stop = &stop;
    QVERIFY(stop.addReaction(&count, &a));
    stop.raiseFromSignalHandler(EStopSource::Keyboard);
    QVERIFY(stop.raisedBy(EStopSource::Keyboard));
    QCOMPARE(stop.firstSource(), EStopSource::Keyboard);
    QCOMPARE(a.calls.load(), 0);
  }

  void registrationIsBounded() {
    EmergencyStop stop;
    std::vector<Counter> counters(EmergencyStop::kMaxReactions + 1);
    for (std::size_t i = 0; i < EmergencyStop::kMaxReactions; ++i) {
      counters[i].stop = &stop;
      QVERIFY(stop.addReaction(&count, &counters[i]));
    }
    QVERIFY(!stop.addReaction(&count, &counters.back()));
    stop.raise(EStopSource::Software);
    for (std::size_t i = 0; i < EmergencyStop::kMaxReactions; ++i) {
      QCOMPARE(counters[i].calls.load(), 1);
    }
    QCOMPARE(counters.back().calls.load(), 0);
  }

  void registeringWhileAnotherThreadRaises() {
    EmergencyStop stop;
    std::vector<Counter> counters(EmergencyStop::kMaxReactions);
    for (Counter& c : counters) {
      c.stop = &stop;
    }
    std::atomic<bool> done{false};
    std::atomic<int> raises{0};
    std::thread raiser([&] {
      while (!done) {
        stop.raise(EStopSource::Udp);
        raises.fetch_add(1);
      }
    });
    for (Counter& c : counters) {
      QVERIFY(stop.addReaction(&count, &c));
      std::this_thread::yield();
    }
    const int before = raises.load();
    while (raises.load() < before + 10) {
      std::this_thread::yield();
    }
    done = true;
    raiser.join();
    // Registered in order, so each reaction ran at most as often as the one before it, and the last
    // one ran after its registration (a half-written slot would have crashed or called nothing).
    for (std::size_t i = 1; i < counters.size(); ++i) {
      QVERIFY(counters[i].calls.load() <= counters[i - 1].calls.load());
    }
    QVERIFY(counters.back().calls.load() >= 1);
  }
};

QTEST_GUILESS_MAIN(TstEmergencyStop)
#include "tst_emergency_stop.moc"
