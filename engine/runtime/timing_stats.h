#pragma once
// Wake-up latency and overrun statistics of a periodic loop. Latency is measured the way cyclictest
// measures it: actual wake-up time minus the absolute deadline, in a histogram with one-microsecond
// bins (REALTIME_GAZE_TRACKING.md 1.8), so our figures and cyclictest's can be compared directly.
//
// One writer (the loop's thread) and any number of readers. Readers get a consistent snapshot
// through a seqlock: the writer makes the sequence odd, updates, makes it even; a reader retries
// when the sequence changed under it. All fields are atomics accessed relaxed, so a torn read is
// only ever discarded, never undefined behaviour. The writer never waits for a reader.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace reachstim {

struct TimingSnapshot {
  std::uint64_t ticks = 0;             // ticks executed
  std::uint64_t overruns = 0;          // ticks that finished after the next deadline
  std::uint64_t skipped_periods = 0;   // periods dropped to resynchronise after overruns
  std::uint64_t latency_overflow = 0;  // wake-ups later than the histogram's range
  double latency_min_us = 0.0;
  double latency_p50_us = 0.0;  // lower edge of the 1 us bin (cyclictest also prints whole us)
  double latency_p99_us = 0.0;
  double latency_max_us = 0.0;  // exact, also when it lies beyond the histogram
  double latency_mean_us = 0.0;
  double exec_max_us = 0.0;  // time spent inside the tick handler
  double exec_mean_us = 0.0;
};

class TimingStats {
 public:
  static constexpr std::size_t kBinCount = 10000;  // 1 us bins covering [0, 10 ms); beyond: overflow

  TimingStats() = default;
  TimingStats(const TimingStats&) = delete;
  TimingStats& operator=(const TimingStats&) = delete;

  // Writer thread only; real-time safe. Negative latencies (clock granularity) count as 0.
  void recordTick(std::int64_t wake_latency_ns, std::int64_t exec_ns) noexcept;
  // Writer thread only; real-time safe. One overrun that made the loop skip skipped_periods periods.
  void recordOverrun(std::uint64_t skipped_periods) noexcept;
  // Only while no writer is running (e.g. before a runner starts); real-time safe.
  void reset() noexcept;
  // Any thread; not real-time safe (allocates a copy of the histogram). Consistent snapshot.
  TimingSnapshot snapshot() const;

 private:
  void beginWrite() noexcept;
  void endWrite() noexcept;

  std::atomic<std::uint64_t> sequence_{0};  // odd while the writer is updating
  std::atomic<std::uint64_t> ticks_{0};
  std::atomic<std::uint64_t> overruns_{0};
  std::atomic<std::uint64_t> skipped_{0};
  std::atomic<std::uint64_t> overflow_{0};
  std::atomic<std::int64_t> minLatencyNs_{0};
  std::atomic<std::int64_t> maxLatencyNs_{0};
  std::atomic<std::uint64_t> sumLatencyNs_{0};
  std::atomic<std::int64_t> maxExecNs_{0};
  std::atomic<std::uint64_t> sumExecNs_{0};
  std::array<std::atomic<std::uint32_t>, kBinCount> bins_{};  // 2^32 ticks at 25 Hz = 5 years
};

}  // namespace reachstim
