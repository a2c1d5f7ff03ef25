#include "engine/runtime/timing_stats.h"

#include <cmath>
#include <vector>

namespace reachstim {

namespace {

constexpr auto kRelaxed = std::memory_order_relaxed;

// Single writer: a relaxed load + store is enough and avoids a locked read-modify-write.
template <typename A, typename V>
void add(A& counter, V delta) noexcept {
  counter.store(counter.load(kRelaxed) + delta, kRelaxed);
}

// Lower edge (us) of the bin holding the value of 1-based rank `rank`, or -1 if it is in overflow.
double binOfRank(const std::vector<std::uint32_t>& bins, std::uint64_t rank) {
  std::uint64_t cumulative = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    cumulative += bins[b];
    if (cumulative >= rank) {
      return static_cast<double>(b);
    }
  }
  return -1.0;
}

}  // namespace

void TimingStats::beginWrite() noexcept {
  sequence_.store(sequence_.load(kRelaxed) + 1, kRelaxed);
  std::atomic_thread_fence(std::memory_order_release);  // odd sequence is visible before the data
}

void TimingStats::endWrite() noexcept {
  sequence_.store(sequence_.load(kRelaxed) + 1, std::memory_order_release);
}

void TimingStats::recordTick(std::int64_t wake_latency_ns, std::int64_t exec_ns) noexcept {
  const std::int64_t latency = wake_latency_ns < 0 ? 0 : wake_latency_ns;
  const std::int64_t exec = exec_ns < 0 ? 0 : exec_ns;
  beginWrite();
  const std::uint64_t n = ticks_.load(kRelaxed);
  if (n == 0 || latency < minLatencyNs_.load(kRelaxed)) {
    minLatencyNs_.store(latency, kRelaxed);
  }
  if (latency > maxLatencyNs_.load(kRelaxed)) {
    maxLatencyNs_.store(latency, kRelaxed);
  }
  if (exec > maxExecNs_.load(kRelaxed)) {
    maxExecNs_.store(exec, kRelaxed);
  }
  add(sumLatencyNs_, static_cast<std::uint64_t>(latency));
  add(sumExecNs_, static_cast<std::uint64_t>(exec));
  const std::uint64_t bin = static_cast<std::uint64_t>(latency / 1000);
  if (bin < kBinCount) {
    add(bins_[bin], 1u);
  } else {
    add(overflow_, 1u);
  }
  ticks_.store(n + 1, kRelaxed);
  endWrite();
}

void TimingStats::recordOverrun(std::uint64_t skipped_periods) noexcept {
  beginWrite();
  add(overruns_, 1u);
  add(skipped_, skipped_periods);
  endWrite();
}

void TimingStats::reset() noexcept {
  beginWrite();
  for (auto& bin : bins_) {
    bin.store(0, kRelaxed);
  }
  for (auto* counter : {&ticks_, &overruns_, &skipped_, &overflow_, &sumLatencyNs_, &sumExecNs_}) {
    counter->store(0, kRelaxed);
  }
  minLatencyNs_.store(0, kRelaxed);
  maxLatencyNs_.store(0, kRelaxed);
  maxExecNs_.store(0, kRelaxed);
  endWrite();
}

TimingSnapshot TimingStats::snapshot() const {
  std::vector<std::uint32_t> bins(kBinCount);
  TimingSnapshot s;
  std::int64_t minNs = 0, maxNs = 0, maxExecNs = 0;
  std::uint64_t sumNs = 0, sumExecNs = 0;
  for (;;) {
    const std::uint64_t before = sequence_.load(std::memory_order_acquire);
    if (before & 1u) {
      continue;  // the writer is in the middle of an update, which takes microseconds
    }
    s.ticks = ticks_.load(kRelaxed);
    s.overruns = overruns_.load(kRelaxed);
    s.skipped_periods = skipped_.load(kRelaxed);
    s.latency_overflow = overflow_.load(kRelaxed);
    minNs = minLatencyNs_.load(kRelaxed);
    maxNs = maxLatencyNs_.load(kRelaxed);
    maxExecNs = maxExecNs_.load(kRelaxed);
    sumNs = sumLatencyNs_.load(kRelaxed);
    sumExecNs = sumExecNs_.load(kRelaxed);
    for (std::size_t b = 0; b < kBinCount; ++b) {
      bins[b] = bins_[b].load(kRelaxed);
    }
    std::atomic_thread_fence(std::memory_order_acquire);  // data reads happen before the re-check
    if (sequence_.load(kRelaxed) == before) {
      break;
    }
  }
  if (s.ticks == 0) {
    return s;
  }
  const double n = static_cast<double>(s.ticks);
  s.latency_min_us = static_cast<double>(minNs) / 1000.0;
  s.latency_max_us = static_cast<double>(maxNs) / 1000.0;
  s.latency_mean_us = static_cast<double>(sumNs) / n / 1000.0;
  s.exec_max_us = static_cast<double>(maxExecNs) / 1000.0;
  s.exec_mean_us = static_cast<double>(sumExecNs) / n / 1000.0;
  const auto percentile = [&](double p) {
    const auto rank = static_cast<std::uint64_t>(std::ceil(p * n));
    const double bin = binOfRank(bins, rank < 1 ? 1 : rank);
    return bin < 0.0 ? s.latency_max_us : bin;  // the rank lies in overflow: report the maximum
  };
  s.latency_p50_us = percentile(0.50);
  s.latency_p99_us = percentile(0.99);
  return s;
}

}  // namespace reachstim
