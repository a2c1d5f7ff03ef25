// The longest GUI event-loop stall during a trial: the real main window runs a drinking task on the
// virtual patient (25 Hz RealtimeRunner by default, the simulated user answering, the live monitor, the
// arm view and the gaze screen all visible), while a probe timer asks the event loop to run every 5 ms.
// A stall is the time from when a probe was due to when it ran: the longest stretch in which the GUI
// could not have reacted to a click or a key (the emergency stop). Every top-level event dispatch is
// also timed (QApplication::notify), to name what the longest one was.
//
//   bench_gui_stall [--fast F] [--subject S1..S5] [--probe-ms 5] [--no-gaze] [--task drinking]
//                   [--seconds S]
// --fast F runs the trial on the virtual clock F times faster than real time (more telemetry per GUI
// tick: a heavier load on the event loop than a clinic ever sees). --seconds S runs trial after trial
// until S s of wall time have passed (the GUI plotting a trial all along: the load of
// latency_vs_cyclictest.sh's "loaded" case).
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/bedside_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "benchmarks/gui_probe.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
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
using reachstim::bench::TimedApplication;
using reachstim::gui::MainWindow;

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  TimedApplication app(argc, argv);
  gui::BedsideOptions options;
  int probe_ms = 5;
  bool gaze = true;
  QString task = "drinking";
  double seconds = 0.0;  // 0: one trial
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
    } else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) {
      seconds = std::atof(argv[++i]);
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

  bench::StallProbe probe(probe_ms);
  int finished = 0;
  QObject::connect(&window.trialSession(), &gui::TrialController::trialFinished, [&] { ++finished; });
  QElapsedTimer wall;
  wall.start();
  app.startMeasuring();
  probe.start();
  const qint64 limit_ms = seconds > 0.0 ? static_cast<qint64>(seconds * 1000.0) : 15 * 60 * 1000;
  int started = 0;
  bool timedOut = false;
  bool aborted = false;
  while (true) {
    if (finished == started) {
      if (started > 0 && (seconds <= 0.0 || wall.elapsed() >= limit_ms)) {
        break;
      }
      QTest::mouseClick(window.trialPanel()->runButton(), Qt::LeftButton);
      ++started;
    }
    if (wall.elapsed() >= limit_ms && finished < started) {
      if (seconds <= 0.0) {
        timedOut = true;
        break;
      }
      if (!aborted) {
        window.trialSession().abort();  // time is up: the running trial ends as aborted
        aborted = true;
      }
    }
    QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  probe.stop();
  app.stopMeasuring();
  const bool done = !timedOut;
  const double trial_s = static_cast<double>(wall.elapsed()) * 1e-3;
  if (!done) {
    std::fprintf(stderr, "the trial did not finish within 15 minutes\n");
    return 1;
  }

  const auto& trials = window.trialSession().trials();
  std::printf("GUI event loop during a %s trial, subject %s, %s, platform %s, gaze screen %s\n",
              qPrintable(task), qPrintable(options.subject),
              options.mode == settings::RunMode::RealTime
                  ? "25 Hz RealtimeRunner (wall clock)"
                  : qPrintable(QString("fast mode %1x").arg(options.fast_factor)),
              qPrintable(QGuiApplication::platformName()), gaze ? "shown" : "hidden");
  std::printf(
      "trials: %d in %.1f s wall; the first: outcome %s, %zu movements; telemetry dropped for the "
      "display (last trial): %llu\n",
      finished, trial_s, trials.empty() ? "none" : trials::name(trials.front().outcome),
      trials.empty() ? std::size_t(0) : trials.front().movements.size(),
      static_cast<unsigned long long>(window.trialSession().activity()->telemetryDropped()));
  bench::printEventLoopReport(probe, app, probe_ms);
  return 0;
}
