// The longest GUI event-loop stall during a trial: the real main window runs a drinking task on the
// virtual patient (25 Hz RealtimeRunner by default, the simulated user answering, the live monitor, the
// arm view and the gaze screen all visible), while a probe timer asks the event loop to run every 5 ms.
// A stall is the time from when a probe was due to when it ran: the longest stretch in which the GUI
// could not have reacted to a click or a key (the emergency stop). Every top-level event dispatch is
// also timed (QApplication::notify), to name what the longest one was.
//
//   bench_gui_stall [--fast F] [--subject S1..S5] [--probe-ms 5] [--no-gaze] [--task drinking]
// --fast F runs the trial on the virtual clock F times faster than real time (more telemetry per GUI
// tick: a heavier load on the event loop than a clinic ever sees).
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/bedside_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QMetaEnum>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace reachstim;
using reachstim::gui::MainWindow;

namespace {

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

double percentile(std::vector<double> v, double p) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1)))];
}

// The machine's load (other processes compete for the cores the GUI thread needs).
QString loadAverage() {
  QFile file("/proc/loadavg");
  return file.open(QIODevice::ReadOnly) ? QString::fromLatin1(file.readLine()).section(' ', 0, 2) : "?";
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  TimedApplication app(argc, argv);
  gui::BedsideOptions options;
  int probe_ms = 5;
  bool gaze = true;
  QString task = "drinking";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fast") && i + 1 < argc) {
      options.mode = settings::RunMode::Fast;
      options.fast_factor = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--subject") && i + 1 < argc) {
      options.subject = argv[++i];
    } else if (!std::strcmp(argv[i], "--probe-ms") && i + 1 < argc) {
      probe_ms = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--task") && i + 1 < argc) {
      task = argv[++i];
    } else if (!std::strcmp(argv[i], "--no-gaze")) {
      gaze = false;
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }

  // The set-up is run headless first (the wizard's own time is bench_wizard_time's figure).
  QTemporaryDir dir;
  const auto preset = sim::subjectPreset(options.subject.toStdString());
  if (!preset) {
    std::fprintf(stderr, "%s\n", preset.error().c_str());
    return 2;
  }
  sim::SubjectParams subject = *preset;
  subject.seed = options.seed;
  auto patient = sim::VirtualPatient::create(subject);
  if (!patient) {
    std::fprintf(stderr, "%s\n", patient.error().c_str());
    return 1;
  }
  auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(**patient));
  if (!setup) {
    std::fprintf(stderr, "set-up failed: %s\n", setup.error().c_str());
    return 1;
  }
  const QString calibration = dir.filePath("calibration.json");
  if (auto written = bedside::writeCalibrationFile(calibration, *setup); !written) {
    std::fprintf(stderr, "%s\n", written.error().c_str());
    return 1;
  }

  settings::AppSettings settings(std::make_unique<QSettings>(dir.filePath("gui.ini"), QSettings::IniFormat));
  settings.setExportDirectory(dir.filePath("export"));
  MainWindow window(settings, options, support::simulatedFor(options));
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::fprintf(stderr, "window not exposed\n");
    return 1;
  }
  if (auto loaded = window.setupTab()->loadCalibration(calibration); !loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().c_str());
    return 1;
  }
  if (gaze) {
    window.showGazeScreen();
    window.gazeScreen()->resize(1280, 800);
  }
  if (!window.trialPanel()->selectTask(task)) {
    std::fprintf(stderr, "no task %s\n", qPrintable(task));
    return 2;
  }

  std::vector<double> lateness_ms;  // per probe: how long after it was due it ran
  lateness_ms.reserve(1 << 16);
  QElapsedTimer since;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(probe_ms);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const double elapsed = static_cast<double>(since.nsecsElapsed()) * 1e-6;
    since.start();
    lateness_ms.push_back(std::max(0.0, elapsed - probe_ms));
  });

  bool done = false;
  QObject::connect(&window.trialSession(), &gui::TrialController::trialFinished, [&] { done = true; });
  QElapsedTimer wall;
  wall.start();
  app.startMeasuring();
  since.start();
  probe.start();
  QTest::mouseClick(window.trialPanel()->runButton(), Qt::LeftButton);
  while (!done && wall.elapsed() < 15 * 60 * 1000) {
    QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  probe.stop();
  app.stopMeasuring();
  const double trial_s = static_cast<double>(wall.elapsed()) * 1e-3;
  if (!done) {
    std::fprintf(stderr, "the trial did not finish within 15 minutes\n");
    return 1;
  }

  const auto& trials = window.trialSession().trials();
  const auto count = [&](double above_ms) {
    return std::count_if(lateness_ms.begin(), lateness_ms.end(), [&](double v) { return v > above_ms; });
  };
  std::printf("GUI event loop during a %s trial, subject %s, %s, platform %s, gaze screen %s\n",
              qPrintable(task), qPrintable(options.subject),
              options.mode == settings::RunMode::RealTime
                  ? "25 Hz RealtimeRunner (wall clock)"
                  : qPrintable(QString("fast mode %1x").arg(options.fast_factor)),
              qPrintable(QGuiApplication::platformName()), gaze ? "shown" : "hidden");
  std::printf("trial: %.1f s wall, outcome %s, %zu movements, telemetry dropped for the display: %llu\n",
              trial_s, trials.empty() ? "none" : trials::name(trials.front().outcome),
              trials.empty() ? std::size_t(0) : trials.front().movements.size(),
              static_cast<unsigned long long>(window.trialSession().activity()->telemetryDropped()));
  std::printf("probe every %d ms: %zu probes; lateness median %.2f ms, p99 %.2f ms, p99.9 %.2f ms\n",
              probe_ms, lateness_ms.size(), percentile(lateness_ms, 0.5), percentile(lateness_ms, 0.99),
              percentile(lateness_ms, 0.999));
  std::printf("longest event-loop stall: %.1f ms; stalls over 40 ms (one tick): %ld, over 100 ms: %ld\n",
              lateness_ms.empty() ? 0.0 : *std::max_element(lateness_ms.begin(), lateness_ms.end()),
              static_cast<long>(count(40.0)), static_cast<long>(count(100.0)));
  const char* type = QMetaEnum::fromType<QEvent::Type>().valueToKey(app.longestType());
  std::printf("longest single event dispatch: %.1f ms (%s, %s)\n", app.longestMs(), app.longestReceiver(),
              type ? type : "user event");
  std::printf("load average at the end: %s\n", qPrintable(loadAverage()));
  return 0;
}
