// Replot time of the live monitor (widgets/plots/monitor_view.h) with a full window: 60 s of 25 Hz
// telemetry on every channel (3 angles, 3 reference bands, 4 charges, 3 brakes) and an event every 5 s,
// at 1280x800 on the offscreen platform. Each of N iterations does what one 30 Hz GUI tick does (append
// the new record, refresh() = trim + scroll + fit) and then replots immediately, which is what the
// queued replot costs on the next event-loop turn. Target: median under 8 ms (STYLE.md 8.2). Wall time
// and the thread's CPU time are both printed: on a busy shared machine the wall time includes waiting
// for a core.
//
//   bench_monitor_replot [--replots N=200] [--window S=60] [--size WxH=1280x800] [--save file.png]
#include "widgets/plots/monitor_view.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTest>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace reachstim;
using reachstim::plots::MonitorView;

namespace {

// A plausible record: slow sinusoidal angles, one joint controlled at a time (a band), charges moving
// within their ranges, the controlled joint's brake released.
TelemetryRecord record(long i) {
  TelemetryRecord r;
  const double t = static_cast<double>(i) * kSamplePeriod;
  r.time_s = t;
  r.angles = {0.8 + 0.4 * std::sin(t / 7.0), 0.2 * std::sin(t / 5.0), 1.2 + 0.5 * std::sin(t / 3.0)};
  const int active = static_cast<int>(t / 10.0) % 4;  // 3 = none for a while
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const bool controlled = static_cast<int>(j) == active;
    r.reference[j] = controlled ? r.angles[j] + 0.01 * std::sin(t) : kNoReference;
    r.brakes_locked[j] = !controlled;
  }
  r.charge_uC = {10 + 8 * std::sin(t), 5 + 4 * std::sin(t / 2), 5 + 4 * std::cos(t / 2),
                 25 + 10 * std::sin(t / 3)};
  r.active_joint = active < 3 ? active : -1;
  return r;
}

// CPU time of this thread: the replot's own cost, whatever else the shared machine is running.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  int replots = 200;
  double window_s = 60.0;
  int width = 1280;
  int height = 800;
  const char* save = nullptr;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--replots")) {
      replots = std::max(1, std::atoi(argv[i + 1]));
    } else if (!std::strcmp(argv[i], "--window")) {
      window_s = std::atof(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--size")) {
      std::sscanf(argv[i + 1], "%dx%d", &width, &height);
    } else if (!std::strcmp(argv[i], "--save")) {
      save = argv[i + 1];
    }
  }

  MonitorView view;
  StimulationCalibration calibration{};
  calibration[index(Muscle::Biceps)] = {4.0, 20.0};
  calibration[index(Muscle::DeltoidAnterior)] = {3.0, 10.0};
  calibration[index(Muscle::DeltoidPosterior)] = {3.0, 10.0};
  calibration[index(Muscle::DeltoidMedial)] = {15.0, 40.0};
  view.setCalibration(calibration);
  view.setWindowSeconds(window_s);
  view.resize(width, height);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) {
    std::fprintf(stderr, "window not exposed\n");
    return 1;
  }

  const long fill = std::lround(view.windowSeconds() * kSampleRate);
  std::vector<TelemetryRecord> history;
  for (long i = 0; i <= fill; ++i) {
    history.push_back(record(i));
  }
  view.appendBatch(history.data(), history.size());
  std::vector<Event> events;
  for (double t = 2.0; t < view.windowSeconds(); t += 5.0) {
    events.push_back(
        Event::make(t, static_cast<int>(t) % 3 ? EventKind::PhaseChange : EventKind::BrakeSlip, "bench"));
  }
  view.appendEvents(events.data(), events.size());
  view.refresh();
  view.plot()->replot(QCustomPlot::rpImmediateRefresh);  // warm-up: label caches, buffers

  std::vector<double> replot_ms;
  std::vector<double> tick_ms;
  std::vector<double> replot_cpu_ms;
  QElapsedTimer timer;
  for (int n = 0; n < replots; ++n) {
    const TelemetryRecord next = record(fill + 1 + n);
    timer.start();
    view.appendBatch(&next, 1);
    view.refresh();
    const qint64 before_replot = timer.nsecsElapsed();
    const double cpu_before = threadCpuMs();
    view.plot()->replot(QCustomPlot::rpImmediateRefresh);
    replot_cpu_ms.push_back(threadCpuMs() - cpu_before);
    const qint64 end = timer.nsecsElapsed();
    replot_ms.push_back(static_cast<double>(end - before_replot) * 1e-6);
    tick_ms.push_back(static_cast<double>(end) * 1e-6);
  }
  QApplication::processEvents();  // lets the queued replots go

  const int points = view.plot()->graphCount() * view.angleGraph(Joint::Elbow)->data()->size();
  std::printf("monitor replot, %dx%d offscreen, %.0f s window at 25 Hz, %d graphs, %d points, %d markers\n",
              width, height, view.windowSeconds(), view.plot()->graphCount(), points,
              view.eventMarkerCount());
  std::printf("replot (rpImmediateRefresh), %d runs: median %.2f ms, p95 %.2f ms, max %.2f ms\n", replots,
              percentile(replot_ms, 0.5), percentile(replot_ms, 0.95),
              *std::max_element(replot_ms.begin(), replot_ms.end()));
  std::printf("replot thread CPU time: median %.2f ms, max %.2f ms\n", percentile(replot_cpu_ms, 0.5),
              *std::max_element(replot_cpu_ms.begin(), replot_cpu_ms.end()));
  std::printf("whole GUI tick (append + refresh + replot): median %.2f ms, max %.2f ms\n",
              percentile(tick_ms, 0.5), *std::max_element(tick_ms.begin(), tick_ms.end()));
  if (save) {
    view.grab().save(QString::fromLocal8Bit(save));
  }
  return 0;
}
