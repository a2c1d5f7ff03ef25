// The real ArmSystem tick allocates nothing once a task is running: ArmSystem::tick is driven by the
// engine's RealtimeRunner at a 2 ms period on the virtual patient (each tick advances the patient by
// one 40 ms sample, so the drinking task runs 20 times faster than real time) while the test thread
// answers the task's questions through ArmSystem::post. As in tests/engine/runtime/
// tst_runner_allocations, this executable replaces the global operator new/delete and counts only calls
// made on the tick thread once the first movement has started. It also interposes malloc/calloc/realloc/
// free (forwarding to glibc's own __libc_* functions), so C and Eigen allocations would be counted too,
// and keeps the call stack of the first counted allocations to name the culprit.
// Nobody drains the telemetry ring: the runner must keep ticking and count every refused push.
#include "app/backends/simulated_backends.h"
#include "app/bedside/simulated_setup.h"
#include "app/bedside/headless_trial.h"
#include "app/task_files/task_library.h"
#include "engine/runtime/realtime_runner.h"

#include "tests/support/replace_operator_new.h"  // the operators, over allocate() and release()

#include <QtTest>

#include <cxxabi.h>
#include <execinfo.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <thread>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace {

thread_local bool t_countHere = false;  // set on the tick thread once the first movement runs
thread_local bool t_inHook = false;     // the stack capture itself must not be counted or recurse
std::atomic<long> g_news{0};            // operator new on the counted thread
std::atomic<long> g_deletes{0};
std::atomic<long> g_mallocs{0};  // every malloc-family call on the counted thread (operator new included)
std::atomic<long> g_frees{0};

struct Trace {
  const char* kind = "";
  std::size_t bytes = 0;
  int depth = 0;
  void* frames[32] = {};
};
constexpr int kMaxTraces = 6;
Trace g_traces[kMaxTraces];
std::atomic<int> g_traceCount{0};

void note(const char* kind, std::size_t bytes, std::atomic<long>& counter) {
  if (!t_countHere || t_inHook) {
    return;
  }
  counter.fetch_add(1, std::memory_order_relaxed);
  t_inHook = true;
  const int slot = g_traceCount.fetch_add(1, std::memory_order_relaxed);
  if (slot < kMaxTraces) {
    g_traces[slot].kind = kind;
    g_traces[slot].bytes = bytes;
    g_traces[slot].depth = backtrace(g_traces[slot].frames, 32);
  }
  t_inHook = false;
}

void noteFree(void* p, std::atomic<long>& counter) {
  if (p != nullptr && t_countHere && !t_inHook) {
    counter.fetch_add(1, std::memory_order_relaxed);
  }
}

void* allocate(std::size_t size, std::size_t alignment) {
  note("operator new", size, g_news);
  return reachstim::testing::rawAllocate(size, alignment);
}

void release(void* p) noexcept {
  noteFree(p, g_deletes);
  std::free(p);
}

}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note("malloc", size, g_mallocs);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  note("calloc", count * size, g_mallocs);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  note("realloc", size, g_mallocs);
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note("aligned_alloc", size, g_mallocs);
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  note("memalign", size, g_mallocs);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note("posix_memalign", size, g_mallocs);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) {
    return ENOMEM;
  }
  *out = p;
  return 0;
}
void free(void* p) {
  noteFree(p, g_frees);
  __libc_free(p);
}
}

using namespace reachstim;
using tasks::Question;
using tasks::TaskState;

namespace {

void resetCounts() {
  g_news = 0;
  g_deletes = 0;
  g_mallocs = 0;
  g_frees = 0;
  g_traceCount = 0;
}

// The first counted allocations with their call stacks (demangled where the symbol is exported).
QString tracesText() {
  QString out;
  const int n = std::min(g_traceCount.load(), kMaxTraces);
  for (int i = 0; i < n; ++i) {
    const Trace& t = g_traces[i];
    out += QString("\n--- %1 of %2 bytes on the tick thread:").arg(t.kind).arg(t.bytes);
    char** symbols = backtrace_symbols(t.frames, t.depth);
    for (int f = 2; f < t.depth && f < 22; ++f) {  // 0, 1: note() and the hook itself
      QString line = symbols != nullptr ? QString::fromLocal8Bit(symbols[f]) : QString("?");
      const int open = line.indexOf('('), plus = line.indexOf('+', open);
      if (open >= 0 && plus > open + 1) {
        const QByteArray mangled = line.mid(open + 1, plus - open - 1).toLatin1();
        int status = 0;
        char* demangled = abi::__cxa_demangle(mangled.constData(), nullptr, nullptr, &status);
        if (status == 0 && demangled != nullptr) {
          line = QString::fromLatin1(demangled).left(160);
        }
        std::free(demangled);
      }
      out += "\n    " + line;
    }
    std::free(symbols);
  }
  return out;
}

// The tick the runner calls: ArmSystem::tick, then the patient's physics for one 40 ms sample.
// Counting starts on this thread in the tick after the mover first became busy.
class CountingPlant final : public TickHandler {
 public:
  CountingPlant(bedside::ArmSystem& system, sim::VirtualPatient& patient)
      : system_(system), patient_(patient) {}
  void tick(const TickContext& context) noexcept override {
    t_countHere = armed_;
    system_.tick(context);
    patient_.advance(kSamplePeriod);
    if (!armed_ && system_.mover().busy()) {
      armed_ = true;
      movementStartedAtTick.store(static_cast<long>(context.index), std::memory_order_release);
    }
    ticks.fetch_add(1, std::memory_order_release);
  }

  std::atomic<long> ticks{0};
  std::atomic<long> movementStartedAtTick{-1};

 private:
  bedside::ArmSystem& system_;
  sim::VirtualPatient& patient_;
  bool armed_ = false;  // tick thread only
};

// The simulated user on the test thread: answers each question once, and waits two ticks after each
// answer so the tick has taken it before the question is read again.
class User {
 public:
  User(bedside::ArmSystem& system, const CountingPlant& plant) : system_(system), plant_(plant) {}
  bool startAgain = false;  // START after the task ended

  // Polls until done() or the wall-clock timeout; false on timeout.
  template <typename Done>
  bool answerUntil(Done&& done, double timeout_s) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline) {
        return false;
      }
      const Question q = system_.question();
      const TaskState state = system_.taskState();
      const bool over = state == TaskState::Completed || state == TaskState::Aborted ||
                        state == TaskState::Stopped || state == TaskState::EmergencyStopped;
      bool posted = false;
      if (q == Question::Start && (!started_ || (startAgain && !over))) {
        posted = system_.post(bedside::TaskCommand::Start);
        started_ = true;
      } else if (q == Question::ConfirmCancel || q == Question::GoStop) {
        posted = system_.post(bedside::TaskCommand::AnswerGo);
      } else if (q == Question::HandAction) {
        posted = system_.post(bedside::TaskCommand::HandActionDone);
      }
      if (posted) {
        const long at = plant_.ticks.load(std::memory_order_acquire);
        while (plant_.ticks.load(std::memory_order_acquire) < at + 2 &&
               std::chrono::steady_clock::now() < deadline) {
          std::this_thread::sleep_for(std::chrono::microseconds(500));
        }
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
    }
    return true;
  }

 private:
  bedside::ArmSystem& system_;
  const CountingPlant& plant_;
  bool started_ = false;
};

RealtimeOptions runnerOptions() {
  RealtimeOptions options;
  options.period_s = 0.002;
  options.request_fifo = true;  // the real configuration; falls back with a warning if refused
  options.priority = 50;
  return options;
}

}  // namespace

class TstArmSystemAllocations : public QObject {
  Q_OBJECT
  sim::SubjectParams subject_;
  bedside::SetupResult setup_;
  tasks::TaskDefinition drinking_;

  // The trial's system set-up, with the supervisor's timing allowances widened: on a shared CI machine
  // a 2 ms wall-clock loop overruns and gets descheduled, which must not turn this into a fault test.
  bedside::ArmSystemSetup systemSetup() const {
    bedside::ArmSystemSetup s = bedside::armSystemSetup(setup_, true);
    s.safety.max_consecutive_overruns = 1'000'000;
    s.safety.sensor_stale_after_s = 30.0;
    return s;
  }

 private slots:
  void initTestCase() {
    void* warm[4];
    QVERIFY(backtrace(warm, 4) > 0);  // loads the unwinder now, not inside the first counted call
    auto subject = sim::subjectPreset("S1");
    QVERIFY(subject.ok());
    subject_ = *subject;
    auto created = sim::VirtualPatient::create(subject_);
    QVERIFY(created.ok());
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(*created.value()));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    setup_ = *setup;
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY(task.ok());
    drinking_ = *task;
  }

  void theCountersSeeOnlyTheFlaggedThread() {  // so the zeros below mean something
    resetCounts();
    t_countHere = true;
    void* volatile p = std::malloc(24);
    std::free(p);
    auto* volatile q = new int(7);
    delete q;
    t_countHere = false;
    p = std::malloc(24);
    std::free(p);
    QCOMPARE(g_news.load(), 1L);
    QCOMPARE(g_deletes.load(), 1L);
    QCOMPARE(g_mallocs.load(), 2L);  // the malloc and the one under operator new
    QCOMPARE(g_frees.load(), 2L);
    QVERIFY(g_traceCount.load() >= 2);
    QVERIFY(tracesText().contains("malloc"));
    std::thread other([] {
      void* volatile r = std::malloc(8);
      std::free(r);
    });
    other.join();
    QCOMPARE(g_mallocs.load(), 2L);
  }

  void drinkingTaskTickAllocatesNothingAndSurvivesAStalledConsumer() {
    sim::VirtualPatientOptions options;
    options.initial_angles = setup_.rest;
    auto created = sim::VirtualPatient::create(subject_, options);
    QVERIFY(created.ok());
    auto patient = std::move(created.value());
    EmergencyStop stop;
    auto system = std::make_unique<bedside::ArmSystem>(*patient, *patient, *patient, stop, systemSetup());
    QVERIFY(system->load(drinking_, bedside::taskContextFor(&*patient, setup_, drinking_, 7)).ok());
    CountingPlant plant(*system, *patient);
    User user(*system, plant);
    RealtimeRunner runner(runnerOptions());
    resetCounts();
    QVERIFY(runner.start(plant).ok());

    // The whole task: START, confirm, eight movements, two hand actions, GO after drinking.
    const bool completed =
        user.answerUntil([&] { return system->taskState() == TaskState::Completed; }, 60.0);
    // Nobody has drained the telemetry ring: it fills after 4096 ticks; the loop must keep ticking.
    const bool overflowed = user.answerUntil([&] { return system->telemetry().dropped() >= 100; }, 60.0);
    const long news = g_news.load(), deletes = g_deletes.load();
    const long mallocs = g_mallocs.load(), frees = g_frees.load();
    const QString traces = tracesText();
    const bool latched = system->safetyLatched();
    runner.stop();  // counts read before: the thread's own teardown frees its state

    QVERIFY(completed);
    QVERIFY(!latched);
    QVERIFY(plant.movementStartedAtTick.load() > 0);
    QVERIFY2(
        news == 0 && deletes == 0,
        qPrintable(
            QString("%1 operator new, %2 delete on the tick thread%3").arg(news).arg(deletes).arg(traces)));
    QVERIFY2(mallocs == 0 && frees == 0,
             qPrintable(QString("%1 malloc-family calls, %2 free on the tick thread%3")
                            .arg(mallocs)
                            .arg(frees)
                            .arg(traces)));

    QVERIFY(overflowed);
    const long ticks = plant.ticks.load();
    QVERIFY(ticks >= long(bedside::ArmSystem::kTelemetryCapacity) + 100);
    QCOMPARE(long(system->telemetry().sizeApprox()), long(bedside::ArmSystem::kTelemetryCapacity));
    QCOMPARE(long(system->telemetry().dropped()), ticks - long(bedside::ArmSystem::kTelemetryCapacity));
    // Whatever was kept is the oldest, in order and one tick apart (nothing overwritten).
    TelemetryRecord first, second;
    QVERIFY(system->telemetry().tryPop(first));
    QVERIFY(system->telemetry().tryPop(second));
    QVERIFY(second.time_s > first.time_s);
  }

  // A target the arm cannot reach is refused inside the tick (paper 2.5: the central controller checks
  // the inverse kinematics). The refusal must be as allocation-free as the rest of the tick.
  void refusingAnUnreachableTargetInTheTickAllocatesNothing() {
    sim::VirtualPatientOptions options;
    options.initial_angles = setup_.rest;
    auto created = sim::VirtualPatient::create(subject_, options);
    QVERIFY(created.ok());
    auto patient = std::move(created.value());
    EmergencyStop stop;
    auto system = std::make_unique<bedside::ArmSystem>(*patient, *patient, *patient, stop, systemSetup());
    QVERIFY(system->load(drinking_, bedside::taskContextFor(&*patient, setup_, drinking_, 7)).ok());
    const int cup = system->objectSlot("cup");
    QVERIFY(cup >= 0);
    CountingPlant plant(*system, *patient);
    User user(*system, plant);
    RealtimeRunner runner(runnerOptions());
    resetCounts();
    QVERIFY(runner.start(plant).ok());
    // While the first movement (above the cup) runs, the tracker reports the cup 2 m away: the second
    // movement (down to the cup) is refused in the tick and the task aborts.
    const bool moving = user.answerUntil([&] { return plant.movementStartedAtTick.load() >= 0; }, 30.0);
    const bool posted = system->post(bedside::TaskCommand::SetObject, cup, Eigen::Vector3d(2.0, 0.0, 0.0));
    const bool aborted = user.answerUntil([&] { return system->taskState() == TaskState::Aborted; }, 60.0);
    const long ticksAtAbort = plant.ticks.load();
    while (plant.ticks.load() < ticksAtAbort + 10) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const long news = g_news.load(), mallocs = g_mallocs.load();
    const QString traces = tracesText();
    runner.stop();

    QVERIFY(moving);
    QVERIFY(posted);
    QVERIFY(aborted);
    QCOMPARE(int(system->task().abortReason()), int(tasks::AbortReason::MovementFailed));
    Event e;
    bool refused = false;
    while (system->events().tryPop(e)) {
      refused = refused ||
                (e.kind == EventKind::SafetyFault && std::strstr(e.detail.data(), "outside the workspace"));
    }
    QVERIFY(refused);
    QVERIFY2(
        news == 0 && mallocs == 0,
        qPrintable(QString("%1 operator new, %2 malloc-family calls%3").arg(news).arg(mallocs).arg(traces)));
  }
};

QTEST_GUILESS_MAIN(TstArmSystemAllocations)
#include "tst_arm_system_allocations.moc"
