// The per-tick methods of TaskStateMachine must not allocate: this executable counts every global
// operator new while a whole drinking task (and an abort and an emergency stop) runs after load().
#include "engine/tasks/task_state_machine.h"
#include "tests/engine/tasks/drinking_fixture.h"

#include <QtTest>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<int> g_allocations{0};

void* countedAlloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return countedAlloc(size);
}
void* operator new[](std::size_t size) {
  return countedAlloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

using namespace reachstim;
using namespace reachstim::tasks;
using namespace reachstim::tasks::testing;
using motion::MovementOutcome;

class TstTaskMachineAllocation : public QObject {
  Q_OBJECT

  // Runs the task to its end with every input the tick can deliver; returns the movements taken.
  static int runDrinking(TaskStateMachine& m) {
    int movements = 0;
    double t = 0.0;
    m.start(t);
    m.setObjectPosition("cup", kCup);
    for (int guard = 0; guard < 100 && m.running(); ++guard, t += 0.04) {
      (void)m.question();
      (void)m.questionText();
      (void)m.currentStep();
      switch (m.state()) {
        case TaskState::WaitingForMover:
          if (const auto c = m.takeMovement(t)) {
            ++movements;
            (void)m.movementName(m.movementIndex());
            m.movementFinished(t, MovementOutcome::Reached, c->target_g, c->angles);
          }
          break;
        case TaskState::WaitingForHandAction:
          m.handActionDone(t);
          break;
        default:
          m.answer(t, Answer::Go);
          break;
      }
    }
    return movements;
  }

 private slots:
  void perTickMethodsDoNotAllocate() {
    FixedEventBuffer<512> events;
    TaskStateMachine m(events);
    QVERIFY(m.load(drinkingTask(), drinkingContext()).ok());  // set-up may allocate

    g_allocations = 0;
    g_counting = true;
    const int movements = runDrinking(m);
    const TaskState completed = m.state();
    m.start(10);
    m.answer(10, Answer::Go);
    m.abort(10);
    m.start(11);
    m.emergencyStop(11);
    m.reset(12);
    g_counting = false;

    QCOMPARE(movements, 8);
    QCOMPARE(completed, TaskState::Completed);
    QCOMPARE(m.state(), TaskState::Standby);
    QCOMPARE(g_allocations.load(), 0);
  }

  void theCounterSeesAllocations() {  // proves the test above can fail
    g_allocations = 0;
    g_counting = true;
    auto* p = new std::vector<int>(100);
    g_counting = false;
    delete p;
    QVERIFY(g_allocations.load() >= 1);
  }
};

QTEST_GUILESS_MAIN(TstTaskMachineAllocation)
#include "tst_task_machine_allocation.moc"
