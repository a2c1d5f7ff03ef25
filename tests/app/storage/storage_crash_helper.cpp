// Helper of tst_storage_crash and tst_storage_postgres: records a synthetic 25 Hz telemetry stream,
// produced at wall-clock pace, into DB (a file or a postgresql:// URL) until it is killed, or for SECONDS
// and then finishes the trial as completed (exit code 0 when every record was written). After every pushed
// sample it overwrites SIDECAR with that sample's number and time (one pwrite, no fsync: a killed process's
// writes stay in the page cache), so the test knows what had been produced when the kill came, however loaded
// the machine was.
//
//   storage_crash_helper DB SIDECAR [SECONDS]   prints "recording <trial id>" once the trial row exists
#include "app/storage/recorder.h"
#include "engine/common/c_format.h"

#include <QCoreApplication>
#include <QFile>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

using namespace reachstim;

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // Qt SQL loads its driver plugin through the application
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: storage_crash_helper DB SIDECAR [SECONDS]\n");
    return 2;
  }
  const int seconds = argc == 4 ? std::atoi(argv[3]) : 600;  // 10 minutes if nobody kills it
  auto telemetry = std::make_unique<SpscQueue<TelemetryRecord, 4096>>();
  auto events = std::make_unique<SpscQueue<Event, 512>>();
  storage::Recorder recorder(storage::storeAt(QString::fromLocal8Bit(argv[1])), *telemetry, *events);
  storage::TrialStart start;
  start.subject = "S1";
  start.task = "crash";
  auto id = recorder.beginTrial(start);
  if (!id) {
    std::fprintf(stderr, "storage_crash_helper: %s\n", id.error().c_str());
    return 1;
  }
  const int sidecar = ::open(argv[2], O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (sidecar < 0) {
    std::perror("storage_crash_helper: sidecar");
    return 1;
  }
  std::printf("recording %lld\n", static_cast<long long>(*id));
  std::fflush(stdout);

  const int samples = 25 * seconds;
  bool saidWaiting = false;
  auto next = std::chrono::steady_clock::now();
  for (int k = 0; k < samples; ++k) {
    TelemetryRecord s;
    s.time_s = k * kSamplePeriod;
    s.angles = {0.001 * k, -0.5, 1.0};
    s.movement = k / 100;
    telemetry->tryPush(s);
    if (k % 25 == 0) {
      events->tryPush(Event::make(s.time_s, EventKind::Info, "second %d", k / 25));
    }
    char line[64];
    const int n =
        formatC(line, sizeof line, "%09d %12.3f\n", k, s.time_s);  // read back with toDouble: always '.'
    if (::pwrite(sidecar, line, static_cast<size_t>(n), 0) != n) {
      std::perror("storage_crash_helper: sidecar write");
    }
    if (recorder.waitingForServer() && !saidWaiting) {
      saidWaiting = true;  // the test checks that the outage was seen (and the trial went on)
      std::printf("waiting for the server at sample %d\n", k);
      std::fflush(stdout);
    }
    next += std::chrono::milliseconds(40);
    std::this_thread::sleep_until(next);
  }
  auto finished = recorder.finishTrial(trials::TrialOutcome::Completed, {});
  if (!finished) {
    std::fprintf(stderr, "storage_crash_helper: %s\n", finished.error().c_str());
    return 1;
  }
  if (recorder.samplesDropped() > 0 || recorder.eventsDropped() > 0) {
    std::fprintf(stderr, "storage_crash_helper: the queues refused records\n");
    return 1;
  }
  return 0;
}
