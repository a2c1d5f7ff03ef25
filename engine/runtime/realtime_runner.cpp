#include "engine/runtime/realtime_runner.h"

#include "engine/common/c_format.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace reachstim {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::size_t kPrefaultStackBytes = 64 * 1024;  // more than the tick should ever need

std::int64_t monotonicNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

timespec toTimespec(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(ns % kNsPerS);
  return ts;
}

// Touch the stack the tick will use now, so its pages are not first faulted in during a tick
// (mlockall(2) NOTES).
__attribute__((noinline)) void prefaultStack() noexcept {
  unsigned char buffer[kPrefaultStackBytes];
  std::memset(buffer, 0, sizeof(buffer));
  asm volatile("" : : "r"(buffer) : "memory");  // keeps the compiler from removing the writes
}

}  // namespace

RealtimeRunner::RealtimeRunner(const RealtimeOptions& options) : options_(options) {}

RealtimeRunner::~RealtimeRunner() {
  stop();
}

void RealtimeRunner::warn(const char* format, ...) noexcept {
  const std::size_t used = std::strlen(warning_.data());
  if (used + 1 >= warning_.size()) {
    return;
  }
  char* end = warning_.data() + used;
  const std::size_t room = warning_.size() - used;
  if (used > 0) {
    std::snprintf(end, room, "\n");
    ++end;
  }
  va_list args;
  va_start(args, format);
  vformatC(end, warning_.size() - static_cast<std::size_t>(end - warning_.data()), format, args);
  va_end(args);
}

Result<bool> RealtimeRunner::start(TickHandler& handler) {
  if (running()) {
    return Error{"the real-time runner is already running"};
  }
  if (!(std::isfinite(options_.period_s) && options_.period_s > 0.0 && options_.period_s <= 10.0)) {
    return Error{"the tick period must be in (0, 10] s"};
  }
  if (thread_.joinable()) {
    thread_.join();
  }
  warning_.fill('\0');
  granted_.store(false);
  ready_.store(false);
  stopRequested_.store(false);
  stats_.reset();
  if (options_.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int err = errno;
    warn("mlockall refused (%s): memory is not locked, page faults may delay ticks", std::strerror(err));
  }
  try {
    thread_ = std::thread(&RealtimeRunner::loop, this, &handler);
  } catch (const std::system_error& e) {
    return Error{std::string("could not start the real-time thread: ") + e.what()};
  }
  ready_.wait(false, std::memory_order_acquire);
  running_.store(true, std::memory_order_release);
  return true;
}

void RealtimeRunner::stop() {
  stopRequested_.store(true, std::memory_order_release);
  if (thread_.joinable()) {
    thread_.join();
  }
  running_.store(false, std::memory_order_release);
}

void RealtimeRunner::setUpThread() noexcept {
  pthread_t self = pthread_self();
  if (options_.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options_.cpu, &set);
    const int err = pthread_setaffinity_np(self, sizeof(set), &set);
    if (err != 0) {
      warn("CPU affinity to CPU %d refused (%s)", options_.cpu, std::strerror(err));
    }
  }
  if (options_.request_fifo) {
    sched_param param{};
    param.sched_priority = options_.priority;
    const int err = pthread_setschedparam(self, SCHED_FIFO, &param);  // returns the error number
    if (err != 0) {
      warn("SCHED_FIFO priority %d refused (%s): running at normal priority; grant rtprio or CAP_SYS_NICE",
           options_.priority, std::strerror(err));
    }
  } else {
    warn("SCHED_FIFO not requested: running at normal priority");
  }
  int policy = 0;
  sched_param actual{};
  const bool fifo = pthread_getschedparam(self, &policy, &actual) == 0 && policy == SCHED_FIFO &&
                    actual.sched_priority == options_.priority;
  granted_.store(options_.request_fifo && fifo, std::memory_order_release);
  prefaultStack();
}

double RealtimeRunner::elapsedSeconds() const noexcept {
  const std::int64_t origin = originNs_.load(std::memory_order_acquire);
  return origin == 0 ? 0.0 : static_cast<double>(monotonicNs() - origin) / 1e9;  // 0 before start()
}

void RealtimeRunner::loop(TickHandler* handler) noexcept {
  setUpThread();
  const std::int64_t periodNs = std::llround(options_.period_s * 1e9);
  const std::int64_t origin = monotonicNs() + periodNs;  // tick 0 is due one period from now
  originNs_.store(origin, std::memory_order_release);
  ready_.store(true, std::memory_order_release);
  ready_.notify_all();

  std::int64_t deadline = origin;
  std::uint64_t index = 0;
  std::uint64_t slot = 0;  // periods since origin, including skipped ones
  bool previousOverran = false;
  while (!stopRequested_.load(std::memory_order_acquire)) {
    const timespec due = toTimespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &due, nullptr) == EINTR) {
    }
    if (stopRequested_.load(std::memory_order_acquire)) {
      break;
    }
    const std::int64_t woke = monotonicNs();
    TickContext context;
    context.index = index;
    context.now_s = static_cast<double>(woke - origin) / 1e9;
    context.scheduled_s = static_cast<double>(slot) * options_.period_s;
    context.overrun = previousOverran;
    handler->tick(context);
    const std::int64_t done = monotonicNs();
    stats_.recordTick(woke - deadline, done - woke);

    ++index;
    ++slot;
    deadline += periodNs;
    previousOverran = done > deadline;
    if (previousOverran) {  // skip every period already past; resume on the next future deadline
      const std::int64_t skipped = (done - deadline) / periodNs + 1;
      deadline += skipped * periodNs;
      slot += static_cast<std::uint64_t>(skipped);
      stats_.recordOverrun(static_cast<std::uint64_t>(skipped));
    }
  }
}

}  // namespace reachstim
