// Recorder figures: how many telemetry records per second the SQLite store and the recorder thread
// sustain, and how large one hour of 25 Hz trial makes the database file.
//
//   bench_recorder [--samples N=300000] [--dir DIR (default: a temporary folder)]
//
// 1. TrialStore::appendTelemetry alone, one transaction per batch, at several batch sizes (5 = what the
//    recorder commits every 200 ms at 25 Hz).
// 2. The Recorder end to end: a producer pushes as fast as the queue accepts (it spins when the queue is
//    full, which the real tick never does) and the recorder drains with its default 200 ms period;
//    with ArmSystem's 4096-slot queue and with a 65536-slot one.
// 3. One hour of 25 Hz trial in virtual time (90,000 samples, an event every 2 s, 200 ms batches):
//    the file's size after close, in MB per hour.
#include "app/storage/recorder.h"
#include "app/storage/sql_trial_store.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <thread>

using namespace reachstim;
using namespace reachstim::storage;
using Clock = std::chrono::steady_clock;

namespace {

// Values shaped like a real trial: noisy angles, one joint controlled at a time, charges while active.
TelemetryRecord syntheticSample(std::int64_t k, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 1e-3);
  TelemetryRecord s;
  s.time_s = static_cast<double>(k) * kSamplePeriod;
  const double t = s.time_s;
  s.angles = {0.4 + 0.3 * std::sin(t / 7) + noise(rng), -0.2 + 0.1 * std::sin(t / 11) + noise(rng),
              1.1 + 0.4 * std::sin(t / 5) + noise(rng)};
  const int active = static_cast<int>(k / 250 % 4) - 1;  // 10 s per joint, then 10 s idle
  s.active_joint = active;
  s.phase = active < 0 ? 0 : 2;
  s.movement = static_cast<std::int32_t>(k / 1000);
  for (int j = 0; j < 3; ++j) {
    s.reference[static_cast<std::size_t>(j)] =
        j == active ? s.angles[static_cast<std::size_t>(j)] + 0.01 : kNoReference;
    s.brakes_locked[static_cast<std::size_t>(j)] = j != active;
  }
  s.charge_uC = {active == 2 ? 12.5 + noise(rng) * 100 : 0.0, active == 1 ? 9.0 + noise(rng) * 100 : 0.0, 0.0,
                 active == 0 ? 15.0 + noise(rng) * 100 : 0.0};
  s.tracker_valid = k % 30 != 0;
  s.tracker_k = {0.3 + noise(rng), 0.1 + noise(rng), 1.2 + noise(rng)};
  return s;
}

TrialStart benchStart() {
  TrialStart start;
  start.subject = "BENCH";
  start.task = "synthetic";
  return start;
}

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void storeRate(const QString& dir, std::int64_t total) {
  std::mt19937 rng(1);
  for (std::size_t batch : {5u, 25u, 250u, 2500u}) {
    const QString path = QString("%1/append-%2.sqlite").arg(dir).arg(batch);
    auto store = SqlTrialStore::open(path);
    if (!store) {
      std::printf("open failed: %s\n", store.error().c_str());
      return;
    }
    const std::int64_t id = (*store)->beginTrial(benchStart()).value();
    std::vector<TelemetryRecord> samples(batch);
    const std::int64_t n = batch == 5 ? total / 4 : total;  // small batches are slow: fewer of them
    std::int64_t k = 0;
    const auto t0 = Clock::now();
    while (k < n) {
      for (auto& s : samples) {
        s = syntheticSample(k++, rng);
      }
      if (auto done = (*store)->appendTelemetry(id, samples, {}); !done) {
        std::printf("append failed: %s\n", done.error().c_str());
        return;
      }
    }
    const double elapsed = seconds(Clock::now() - t0);
    std::printf("store append, batch %5zu: %8.0f records/s  (%lld records in %.2f s, %.3f ms per commit)\n",
                batch, static_cast<double>(k) / elapsed, static_cast<long long>(k), elapsed,
                1e3 * elapsed / (static_cast<double>(k) / static_cast<double>(batch)));
  }
}

template <std::size_t Capacity>
void recorderRate(const QString& dir, std::int64_t total) {
  auto telemetry = std::make_unique<SpscQueue<TelemetryRecord, Capacity>>();
  auto events = std::make_unique<SpscQueue<Event, 512>>();
  const QString path = QString("%1/recorder-%2.sqlite").arg(dir).arg(Capacity);
  Recorder recorder(storeAt(path), *telemetry, *events);
  if (auto id = recorder.beginTrial(benchStart()); !id) {
    std::printf("begin failed: %s\n", id.error().c_str());
    return;
  }
  std::mt19937 rng(2);
  const auto t0 = Clock::now();
  for (std::int64_t k = 0; k < total;) {
    const TelemetryRecord s = syntheticSample(k, rng);
    if (telemetry->tryPush(s)) {
      ++k;
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  auto finished = recorder.finishTrial(trials::TrialOutcome::Completed, {});
  const double elapsed = seconds(Clock::now() - t0);
  std::printf(
      "recorder, queue %6zu:     %8.0f records/s  (%llu written in %.2f s; queue-full pushes retried: %llu, "
      "%s)\n",
      Capacity, static_cast<double>(recorder.samplesWritten()) / elapsed,
      static_cast<unsigned long long>(recorder.samplesWritten()), elapsed,
      static_cast<unsigned long long>(telemetry->dropped()), finished ? "closed" : finished.error().c_str());
}

void sizePerHour(const QString& dir) {
  const QString path = dir + "/one-hour.sqlite";
  constexpr std::int64_t kHourSamples = 25 * 3600;
  constexpr std::int64_t kBatch = 5;  // 200 ms at 25 Hz
  std::mt19937 rng(3);
  {
    auto store = SqlTrialStore::open(path);
    if (!store) {
      std::printf("open failed: %s\n", store.error().c_str());
      return;
    }
    const std::int64_t id = (*store)->beginTrial(benchStart()).value();
    std::vector<TelemetryRecord> samples(kBatch);
    std::vector<Event> events;
    for (std::int64_t k = 0; k < kHourSamples;) {
      events.clear();
      for (auto& s : samples) {
        s = syntheticSample(k, rng);
        if (k % 50 == 0) {
          events.push_back(Event::make(s.time_s, EventKind::PhaseChange, "ramp_up:theta_u after %lld ticks",
                                       static_cast<long long>(k)));
        }
        ++k;
      }
      if (auto done = (*store)->appendTelemetry(id, samples, events); !done) {
        std::printf("append failed: %s\n", done.error().c_str());
        return;
      }
    }
    TrialEnd end;
    (*store)->finishTrial(id, end);
  }
  const double mb = static_cast<double>(QFileInfo(path).size()) / 1e6;
  std::printf("one hour of 25 Hz trial (90000 samples, 1800 events): %.1f MB/h  (%.0f bytes per sample)\n",
              mb, mb * 1e6 / kHourSamples);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  std::int64_t samples = 300000;
  QString dir;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--samples") {
      samples = std::atoll(argv[i + 1]);
    } else if (option == "--dir") {
      dir = QString::fromLocal8Bit(argv[i + 1]);
    }
  }
  QTemporaryDir temporary;
  if (dir.isEmpty()) {
    dir = temporary.path();
  }
  std::printf("bench_recorder: %lld samples per run, files in %s\n", static_cast<long long>(samples),
              qPrintable(dir));
  storeRate(dir, samples);
  recorderRate<4096>(dir, samples);
  recorderRate<65536>(dir, samples);
  sizePerHour(dir);
  return 0;
}
