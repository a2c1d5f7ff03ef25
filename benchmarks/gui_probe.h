#pragma once
// What the GUI benchmarks measure about the event loop, in one place (bench_gui_stall, bench_gui_session):
// a probe timer that asks the loop to run every few ms (a stall is how long after it was due a probe ran:
// the longest stretch in which the GUI could not have reacted to a click or the emergency-stop key), the
// outermost event dispatches timed to name the longest, the process's resident memory and the machine's
// load. Header-only; GUI thread.

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QMetaEnum>
#include <QObject>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace reachstim::bench {

// Times each outermost event dispatch; keeps the longest with what received it.
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;

  bool notify(QObject* receiver, QEvent* event) override {
    if (depth_++ > 0) {
      const bool handled = QApplication::notify(receiver, event);
      --depth_;
      return handled;
    }
    const qint64 start = clock_.nsecsElapsed();
    const int type = event->type();  // the event may be deleted by its handler
    const char* name = receiver->metaObject()->className();
    const bool handled = QApplication::notify(receiver, event);
    const double ms = static_cast<double>(clock_.nsecsElapsed() - start) * 1e-6;
    --depth_;
    if (measuring_ && ms > longest_ms_) {
      longest_ms_ = ms;
      longest_receiver_ = name;
      longest_type_ = type;
    }
    return handled;
  }

  void startMeasuring() {
    clock_.start();
    measuring_ = true;
  }
  void stopMeasuring() { measuring_ = false; }
  double longestMs() const { return longest_ms_; }
  const char* longestReceiver() const { return longest_receiver_; }
  int longestType() const { return longest_type_; }

 private:
  QElapsedTimer clock_;
  int depth_ = 0;
  bool measuring_ = false;
  double longest_ms_ = 0.0;
  const char* longest_receiver_ = "";
  int longest_type_ = 0;
};

// Asks the event loop to run every `probe_ms`; records how late each probe ran.
class StallProbe {
 public:
  explicit StallProbe(int probe_ms) : probe_ms_(probe_ms) {
    lateness_ms_.reserve(1 << 20);
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(probe_ms);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const double elapsed = static_cast<double>(since_.nsecsElapsed()) * 1e-6;
      since_.start();
      lateness_ms_.push_back(std::max(0.0, elapsed - probe_ms_));
    });
  }
  void start() {
    since_.start();
    timer_.start();
  }
  void stop() { timer_.stop(); }

  std::size_t probes() const { return lateness_ms_.size(); }
  double longestMs() const {
    return lateness_ms_.empty() ? 0.0 : *std::max_element(lateness_ms_.begin(), lateness_ms_.end());
  }
  double percentileMs(double p) const {
    if (lateness_ms_.empty()) {
      return 0.0;
    }
    std::vector<double> v = lateness_ms_;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
  }
  long countOver(double ms) const {
    return static_cast<long>(
        std::count_if(lateness_ms_.begin(), lateness_ms_.end(), [&](double v) { return v > ms; }));
  }

 private:
  int probe_ms_;
  QTimer timer_;
  QElapsedTimer since_;
  std::vector<double> lateness_ms_;
};

// The machine's load (other processes compete for the cores the GUI thread needs).
inline QString loadAverage() {
  QFile file("/proc/loadavg");
  return file.open(QIODevice::ReadOnly) ? QString::fromLatin1(file.readLine()).section(' ', 0, 2) : "?";
}

// This process's resident memory (VmRSS), MiB; -1 when unknown.
inline double residentMiB() {
  QFile file("/proc/self/status");
  if (!file.open(QIODevice::ReadOnly)) {
    return -1.0;
  }
  // readAll(): a /proc file has no size, so atEnd() is true before the first read.
  for (const QByteArray& line : file.readAll().split('\n')) {
    if (line.startsWith("VmRSS:")) {
      return line.mid(6).trimmed().split(' ').front().toDouble() / 1024.0;
    }
  }
  return -1.0;
}

// The event loop's figures as both GUI benchmarks print them, with the load at the end.
inline void printEventLoopReport(const StallProbe& probe, const TimedApplication& app, int probe_ms) {
  std::printf("probe every %d ms: %zu probes; lateness median %.2f ms, p99 %.2f ms, p99.9 %.2f ms\n",
              probe_ms, probe.probes(), probe.percentileMs(0.5), probe.percentileMs(0.99),
              probe.percentileMs(0.999));
  std::printf("longest event-loop stall: %.1f ms; stalls over 40 ms (one tick): %ld, over 100 ms: %ld\n",
              probe.longestMs(), probe.countOver(40.0), probe.countOver(100.0));
  const char* type = QMetaEnum::fromType<QEvent::Type>().valueToKey(app.longestType());
  std::printf("longest single event dispatch: %.1f ms (%s, %s)\n", app.longestMs(), app.longestReceiver(),
              type ? type : "user event");
  std::printf("load average at the end: %s\n", qPrintable(loadAverage()));
}

}  // namespace reachstim::bench
