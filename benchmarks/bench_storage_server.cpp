// The same store on a SQLite file and on a PostgreSQL server, on this machine: records per second, and how
// long a workstation waits when a trial starts (Recorder::beginTrial: open the store, insert the trial,
// on the server take its lock) and when it ends (Recorder::finishTrial: the last batch, the movements,
// the outcome). The server is a throw-away one on loopback (tests/support/postgres_server.h, fsync on:
// the figures include the server's WAL flush at every commit).
//
//   bench_storage_server [--records N=50000] [--trials N=20]
#include "app/storage/recorder.h"
#include "app/storage/sql_trial_store.h"
#include "tests/support/postgres_server.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

using namespace reachstim;
using namespace reachstim::storage;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

TelemetryRecord sample(std::int64_t k) {
  TelemetryRecord s;
  s.time_s = static_cast<double>(k) * kSamplePeriod;
  s.angles = {0.4 + 1e-4 * static_cast<double>(k), -0.2, 1.1};
  s.reference = {0.41, kNoReference, kNoReference};
  s.charge_uC = {12.5, 0.0, 0.0, 3.0};
  s.tracker_k = {0.3, 0.1, 1.2};
  s.tracker_valid = true;
  return s;
}

TrialStart benchStart() {
  TrialStart start;
  start.subject = "BENCH";
  start.task = "synthetic";
  start.started_at = QDateTime::currentDateTimeUtc();
  return start;
}

// appendTelemetry alone, one transaction per batch.
void recordsPerSecond(const char* name, const QString& location, int records) {
  auto store = SqlTrialStore::open(location);
  if (!store) {
    std::printf("%s: %s\n", name, store.error().c_str());
    return;
  }
  for (int batch : {5, 100, 1000}) {
    auto id = (*store)->beginTrial(benchStart());
    std::vector<TelemetryRecord> rows(static_cast<std::size_t>(batch));
    const auto start = Clock::now();
    std::int64_t k = 0;
    while (k < records) {
      for (auto& row : rows) {
        row = sample(k++);
      }
      if (auto done = (*store)->appendTelemetry(*id, rows, {}); !done) {
        std::printf("%s: %s\n", name, done.error().c_str());
        return;
      }
    }
    const double s = msSince(start) / 1000.0;
    (*store)->finishTrial(*id, TrialEnd{});
    std::printf("%-10s batch %5d: %8.0f records/s  (%lld records in %.2f s; 25 Hz needs 25)\n", name, batch,
                static_cast<double>(k) / s, static_cast<long long>(k), s);
  }
}

struct Waits {
  std::vector<double> begin_ms, end_ms;
};

void print(const char* name, const char* what, std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::printf("%-10s %-5s of a trial: median %6.1f ms, max %6.1f ms (%zu trials)\n", name, what,
              v[v.size() / 2], v.back(), v.size());
}

// The Recorder as the application uses it: begin, 2 s of 25 Hz data, finish with 5 movements.
void trialWaits(const char* name, const QString& location, int trials) {
  Waits waits;
  std::vector<trials::MovementResult> movements(5);
  for (auto& m : movements) {
    m.name = "object";
  }
  for (int t = 0; t < trials; ++t) {
    auto telemetry = std::make_unique<SpscQueue<TelemetryRecord, 4096>>();
    auto events = std::make_unique<SpscQueue<Event, 512>>();
    Recorder recorder(storeAt(location), *telemetry, *events);
    auto start = Clock::now();
    auto id = recorder.beginTrial(benchStart());
    waits.begin_ms.push_back(msSince(start));
    if (!id) {
      std::printf("%s: %s\n", name, id.error().c_str());
      return;
    }
    for (int k = 0; k < 50; ++k) {
      telemetry->tryPush(sample(k));
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    }
    start = Clock::now();
    auto done = recorder.finishTrial(trials::TrialOutcome::Completed, movements);
    waits.end_ms.push_back(msSince(start));
    if (!done) {
      std::printf("%s: %s\n", name, done.error().c_str());
      return;
    }
  }
  print(name, "start", waits.begin_ms);
  print(name, "end", waits.end_ms);
}

int intOption(int argc, char** argv, const char* name, int fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) {
      return std::atoi(argv[i + 1]);
    }
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const int records = intOption(argc, argv, "--records", 50000);
  const int trials = intOption(argc, argv, "--trials", 20);
  QTemporaryDir dir;
  reachstim::testing::PostgresServer server;
  QString error;
  if (!server.start(&error, /*durable=*/true) || !server.createDatabase("bench", &error)) {
    std::fprintf(stderr, "bench_storage_server: %s\n", qPrintable(error));
    return 1;
  }
  const QString sqlite = dir.filePath("bench.sqlite");
  const QString postgres = server.url("bench");
  recordsPerSecond("sqlite", sqlite, records);
  recordsPerSecond("postgresql", postgres, records);
  trialWaits("sqlite", sqlite, trials);
  trialWaits("postgresql", postgres, trials);
  return 0;
}
