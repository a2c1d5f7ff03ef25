#pragma once
// The hand-off of a device that answers each command before the next (the RehaStim 1, the RehaMove 3;
// docs/SCIENCEMODE.md 5.6): the tick posts its newest command into a one-slot mailbox and waits, at most
// until the command's acknowledgement is due, for the I/O thread's answer. The I/O thread serves a stop
// request first (so a stop waits behind no more than the command already on the wire), then the newest
// command, else its idle work. A command the tick stopped waiting for counts as unanswered whatever still
// comes. The protocol's part comes in as the Steps.
//
// Threads: postAndWait() on the tick thread, serve() on the I/O thread, both through the IoThread's lock.

#include "devices/serial/io_thread.h"

#include <QSerialPort>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>

namespace reachstim::serial {

template <class Job, class Outcome>
class ReplyMailbox {
 public:
  // What serve() calls, all on the I/O thread.
  struct Steps {
    std::function<std::chrono::milliseconds()> idle_wait;  // the longest sleep with nothing to do
    std::function<void()> stop;                            // a stop request; the last step when quitting
    std::function<Outcome(const Job&, IoClock::time_point due)> exchange;  // the command and its reply
    // Under the lock: counts the outcome; true when it is a positive answer. `abandoned`: the tick no
    // longer waits for it.
    std::function<bool(const Job&, Outcome&, bool abandoned)> answered;
    std::function<void()> idle;     // nothing posted: read the line, keep the device alive
    std::function<void()> give_up;  // the port vanished during a step (IoThread::giveUp and failAll)
  };

  // Tick thread, `lock` held on io.mutex(). Posts `job`, answered by `due`, and waits until the I/O
  // thread answered it, due plus a hand-back margin passed, or the port is gone. True only when this job
  // was answered positively. Real-time safe (no allocation; a bounded wait).
  bool postAndWait(IoThread& io, std::unique_lock<std::mutex>& lock, const Job& job,
                   IoClock::time_point due) {
    const std::uint64_t seq = ++posted_;
    job_ = job;
    due_ = due;
    io.wake();
    const bool answered =
        done_.wait_until(lock, due + kHandbackMargin, [&] { return answered_ >= seq || !io.connected(); });
    if (!answered) {
      abandoned_ = seq;  // the I/O thread counts it as unanswered, whatever still comes
    }
    return answered && answered_ == seq && positive_;
  }

  // I/O thread, under io.mutex(): everything posted so far has failed (the port is gone); notify() after.
  void failAll() {
    answered_ = posted_;
    positive_ = false;
  }
  void notify() { done_.notify_all(); }

  // I/O thread: serves the mailbox until quitting (after the final stop step).
  void serve(IoThread& io, QSerialPort& port, const Steps& steps) {
    std::unique_lock lock(io.mutex());
    for (;;) {
      io.waitForWork(lock, steps.idle_wait(), [&] { return posted_ > taken_; });
      if (io.quitting() || io.stopRequested()) {
        io.takeStop();
        const bool last = io.quitting();
        lock.unlock();
        steps.stop();
        if (last) {
          return;
        }
      } else if (posted_ > taken_) {
        const std::uint64_t seq = posted_;
        const Job job = job_;
        const IoClock::time_point due = due_;  // the one postAndWait() waits for
        taken_ = seq;
        lock.unlock();
        Outcome outcome = steps.exchange(job, due);
        lock.lock();
        positive_ = steps.answered(job, outcome, abandoned_ >= seq);
        answered_ = seq;
        lock.unlock();
        done_.notify_all();
      } else {
        lock.unlock();
        steps.idle();
      }
      if (!io.vanished().empty() && port.isOpen()) {
        steps.give_up();
      }
      lock.lock();
    }
  }

 private:
  // How long the tick waits beyond the command's due time for the I/O thread to hand the answer back.
  static constexpr std::chrono::milliseconds kHandbackMargin{2};

  // Under the IoThread's lock.
  std::condition_variable done_;  // postAndWait() waits here
  Job job_{};
  IoClock::time_point due_{};
  std::uint64_t posted_ = 0;     // sequence number of the last job posted
  std::uint64_t taken_ = 0;      // ... taken by the I/O thread
  std::uint64_t answered_ = 0;   // ... answered
  std::uint64_t abandoned_ = 0;  // the last job the tick stopped waiting for
  bool positive_ = false;        // the answer to `answered_`
};

}  // namespace reachstim::serial
