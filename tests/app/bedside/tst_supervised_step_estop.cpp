// The stops that do not wait, through the one supervised step: raising the emergency stop stops the
// stimulator and locks the brakes from the raising thread at once (the reactions the step registers),
// the next tick latches as before, and a stop raised while a tick is deciding is repeated after that
// tick's writes. A device whose port vanished stops the very tick that reads it; a negative
// acknowledgement stops the next tick (the first that knows of it).
#include "app/bedside/supervised_step.h"

#include <QtTest>

#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

using namespace reachstim;
using namespace reachstim::bedside;

namespace {

// Every device call in order, with the thread that made it.
struct Journal {
  std::mutex mutex;
  std::vector<std::pair<std::string, std::thread::id>> calls;
  void add(const std::string& what) {
    std::lock_guard lock(mutex);
    calls.emplace_back(what, std::this_thread::get_id());
  }
  std::vector<std::string> names() {
    std::lock_guard lock(mutex);
    std::vector<std::string> out;
    for (const auto& c : calls) {
      out.push_back(c.first);
    }
    return out;
  }
};

class JournalStimulator final : public Stimulator {
 public:
  explicit JournalStimulator(Journal& j) : journal_(j) {}
  bool send(const MuscleArray& charge) override {
    journal_.add(charge == MuscleArray{} ? "send zero" : "send");
    return true;
  }
  void stopAll() override { journal_.add("stopAll"); }
  std::string description() const override { return "journal"; }
  std::optional<StimulatorAcks> acknowledgements() const override {
    return StimulatorAcks{sent, sent - nacked, nacked, 0};
  }
  bool connected() const override { return present; }

  bool present = true;
  std::uint64_t sent = 0;
  std::uint64_t nacked = 0;

 private:
  Journal& journal_;
};

class JournalExoskeleton final : public Exoskeleton {
 public:
  explicit JournalExoskeleton(Journal& j) : journal_(j) {}
  ExoskeletonReading read() override {
    ExoskeletonReading r;
    r.angles = {0.3, 0.1, 0.5};
    r.valid = true;
    r.sample_time_s = time_s_ += 0.04;
    return r;
  }
  void setBrakes(const BrakeArray& lock) override {
    journal_.add(lock == BrakeArray{true, true, true} ? "setBrakes locked" : "setBrakes");
  }
  void lockAllBrakes() override { journal_.add("lockAllBrakes"); }
  bool connected() const override { return present; }

  bool present = true;

 private:
  Journal& journal_;
  double time_s_ = 0.0;
};

class NoTracker final : public HandTracker {
 public:
  TrackerSample latest() override { return {}; }
};

// Proposes a charge with the elbow free; runs `during` inside decide() (a raise from "another thread"
// at that moment of the tick).
class Client final : public StepClient {
 public:
  std::function<void()> during;
  SupervisedOutput last;
  ActuatorCommand decide(const SensorFrame&, const TickContext&) noexcept override {
    if (during) {
      during();
    }
    ActuatorCommand c;
    c.charge_uC[index(Muscle::Biceps)] = 2.0;
    c.brakes_lock = {true, true, false};
    return c;
  }
  void publish(const SupervisedOutput& output, TelemetryRecord&, const TickContext&) noexcept override {
    last = output;
  }
};

SafetyLimits limits() {
  SafetyLimits l;
  l.max_charge_uC = {10, 10, 10, 10};
  l.angle_min = {-1, -1, -1};
  l.angle_max = {2, 2, 2};
  return l;
}

TickContext tickAt(std::uint64_t k) {
  TickContext c;
  c.index = k;
  c.now_s = c.scheduled_s = static_cast<double>(k) * kSamplePeriod;
  return c;
}

}  // namespace

class TstSupervisedStepEstop : public QObject {
  Q_OBJECT

 private slots:
  void raiseStopsTheDevicesFromTheRaisingThread() {
    Journal journal;
    JournalStimulator stim(journal);
    JournalExoskeleton exo(journal);
    NoTracker tracker;
    EmergencyStop stop;
    SupervisedStep step(stim, exo, tracker, stop, limits());
    SupervisedStep again(stim, exo, tracker, stop, limits());  // a second activity on the same devices
    Client client;
    step.run(tickAt(0), client);
    QVERIFY(!client.last.latched);
    QCOMPARE(journal.names(), (std::vector<std::string>{"send", "setBrakes"}));

    std::thread::id raiser;
    std::thread other([&] {
      raiser = std::this_thread::get_id();
      stop.raise(EStopSource::GazeIcon);
    });
    other.join();
    // At once, before any tick, from that thread; once each although two steps registered them.
    {
      std::lock_guard lock(journal.mutex);
      QCOMPARE(int(journal.calls.size()), 4);
      QCOMPARE(journal.calls[2].first, std::string("stopAll"));
      QCOMPARE(journal.calls[3].first, std::string("lockAllBrakes"));
      QVERIFY(journal.calls[2].second == raiser && journal.calls[3].second == raiser);
    }
    // The tick still latches: zero charge, locked brakes, the event.
    step.run(tickAt(1), client);
    QVERIFY(client.last.newly_latched);
    QCOMPARE(client.last.event.kind, EventKind::EmergencyStop);
    const auto names = journal.names();
    QCOMPARE(std::vector<std::string>(names.begin() + 4, names.end()),
             (std::vector<std::string>{"send zero", "stopAll", "setBrakes locked"}));
  }

  void stopRaisedDuringATickIsRepeatedAfterItsWrites() {
    Journal journal;
    JournalStimulator stim(journal);
    JournalExoskeleton exo(journal);
    NoTracker tracker;
    EmergencyStop stop;
    SupervisedStep step(stim, exo, tracker, stop, limits());
    Client client;
    step.run(tickAt(0), client);
    // The supervisor has not looked yet when decide() runs, so it sees this stop in this very tick.
    client.during = [&] { stop.raise(EStopSource::Button); };
    step.run(tickAt(1), client);
    QVERIFY(client.last.newly_latched);
    // A raise after the supervisor's check: the writes of the proposal follow, then the reactions again.
    Journal late;
    JournalStimulator stim2(late);
    JournalExoskeleton exo2(late);
    EmergencyStop stop2;
    struct RaiseInSend final : public Stimulator {
      JournalStimulator& inner;
      EmergencyStop& stop;
      RaiseInSend(JournalStimulator& i, EmergencyStop& s) : inner(i), stop(s) {}
      bool send(const MuscleArray& q) override {
        const bool ok = inner.send(q);
        stop.raise(EStopSource::Keyboard);  // lands while the tick writes
        return ok;
      }
      void stopAll() override { inner.stopAll(); }
      std::string description() const override { return "raises in send"; }
    } raising(stim2, stop2);
    SupervisedStep step3(raising, exo2, tracker, stop2, limits());
    Client plain;
    step3.run(tickAt(0), plain);
    QVERIFY(!plain.last.latched);  // the supervisor looked before the raise
    QCOMPARE(late.names(), (std::vector<std::string>{"send", "stopAll", "lockAllBrakes", "setBrakes",
                                                     "stopAll", "lockAllBrakes"}));
    step3.run(tickAt(1), plain);
    QVERIFY(plain.last.newly_latched);
  }

  void aVanishedPortStopsTheTickThatReadsIt() {
    for (const bool stimulatorGoes : {true, false}) {
      Journal journal;
      JournalStimulator stim(journal);
      JournalExoskeleton exo(journal);
      NoTracker tracker;
      EmergencyStop stop;
      SupervisedStep step(stim, exo, tracker, stop, limits());
      Client client;
      for (std::uint64_t k = 0; k < 5; ++k) {
        step.run(tickAt(k), client);
        QVERIFY(!client.last.latched);
      }
      (stimulatorGoes ? stim.present : exo.present) = false;
      step.run(tickAt(5), client);
      QVERIFY(client.last.newly_latched);
      QCOMPARE(client.last.command.charge_uC, MuscleArray{});
      QCOMPARE(client.last.command.brakes_lock, (BrakeArray{true, true, true}));
      QCOMPARE(client.last.event.kind, EventKind::SafetyFault);
      const std::string detail = client.last.event.detail.data();
      QVERIFY2(detail == (stimulatorGoes ? "stimulator" : "exoskeleton") +
                             std::string(" link lost (its port vanished)"),
               detail.c_str());
    }
  }

  void aNegativeAcknowledgementStopsTheNextTick() {
    Journal journal;
    JournalStimulator stim(journal);
    stim.nacked = 3;  // refusals while the device was opened are not this step's
    JournalExoskeleton exo(journal);
    NoTracker tracker;
    EmergencyStop stop;
    SupervisedStep step(stim, exo, tracker, stop, limits());
    Client client;
    step.run(tickAt(0), client);
    step.run(tickAt(1), client);
    QVERIFY(!client.last.latched);
    ++stim.nacked;  // the device says no to what tick 2 sends
    step.run(tickAt(2), client);
    QVERIFY(!client.last.latched);  // it cannot know before it sent
    step.run(tickAt(3), client);
    QVERIFY(client.last.newly_latched);
    QCOMPARE(client.last.command.charge_uC, MuscleArray{});
    QCOMPARE(std::string(client.last.event.detail.data()),
             std::string("stimulator refused the last command (negative acknowledgement)"));
  }
};

QTEST_GUILESS_MAIN(TstSupervisedStepEstop)
#include "tst_supervised_step_estop.moc"
