// Memory and GUI responsiveness over a simulated one-hour session: the real main window on the virtual
// patient, a session opened in a database (trials recorded as they run), the set-up through the wizard
// (scripted therapist) and then the drinking task trial after trial (the simulated user answering, the
// live monitor, the arm view and the gaze screen open), until the bedside time of set-up plus trials
// reaches the session's length. It prints the resident memory at the start (window open), after the
// set-up, after the first trial and at the end, and the longest event-loop stall over the whole session
// (benchmarks/gui_probe.h). The session runs on the virtual clock, faster than real time (--fast F): the
// bedside time is an hour, the wall time is an hour / F, and each GUI drain pass carries F times the
// records a clinic's does, so the stall is measured under a heavier load than a real session's.
//
//   bench_gui_session [--fast F=20] [--session-s 3600] [--subject S1] [--probe-ms 5] [--no-gaze]
#include "app/gui/bedside_controller.h"
#include "app/gui/gui_recording.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "benchmarks/gui_probe.h"
#include "tests/support/simulated_bedside.h"
#include "tools/scripted_therapist/scripted_therapist.h"
#include "widgets/gaze/gaze_screen.h"

#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace reachstim;

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  bench::TimedApplication app(argc, argv);
  gui::BedsideOptions options;
  options.mode = settings::RunMode::Fast;
  options.fast_factor = 20.0;
  double session_s = 3600.0;
  int probe_ms = 5;
  bool gaze = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--fast") && i + 1 < argc) {
      options.fast_factor = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--session-s") && i + 1 < argc) {
      session_s = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--subject") && i + 1 < argc) {
      options.subject = argv[++i];
    } else if (!std::strcmp(argv[i], "--probe-ms") && i + 1 < argc) {
      probe_ms = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--no-gaze")) {
      gaze = false;
    } else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (!(options.fast_factor > 0.0) || !(session_s > 0.0)) {
    std::fprintf(stderr, "--fast and --session-s must be positive\n");
    return 2;
  }

  QTemporaryDir dir;
  options.database = dir.filePath("session.sqlite");
  settings::AppSettings settings(std::make_unique<QSettings>(dir.filePath("gui.ini"), QSettings::IniFormat));
  settings.setExportDirectory(dir.filePath("export"));
  gui::MainWindow window(settings, options, support::simulatedFor(options));
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::fprintf(stderr, "window not exposed\n");
    return 1;
  }
  if (gaze) {
    window.showGazeScreen();
    window.gazeScreen()->resize(1280, 800);
  }
  gui::SessionForm form;
  form.patientCode = "P-BENCH";
  form.therapist = "bench";
  if (auto opened = window.recording().startSession(form); !opened) {
    std::fprintf(stderr, "session: %s\n", opened.error().c_str());
    return 1;
  }
  QApplication::processEvents();
  const double rssStart = bench::residentMiB();

  bench::StallProbe probe(probe_ms);
  QElapsedTimer wall;
  wall.start();
  app.startMeasuring();
  probe.start();
  tools::ScriptedTherapist therapist(*window.setupTab()->wizard(), {});
  if (auto done = therapist.runSetup(); !done) {
    std::fprintf(stderr, "the set-up did not complete: %s\n", done.error().c_str());
    return 1;
  }
  if (!tools::ScriptedTherapist::waitFor([&] { return window.trialSession().hasSetup(); }, 30.0)) {
    std::fprintf(stderr, "the set-up did not reach the trials\n");
    return 1;
  }
  const double setup_s = window.trialSession().setup().duration_s;
  const double setupWall_s = static_cast<double>(wall.elapsed()) * 1e-3;
  const double rssAfterSetup = bench::residentMiB();
  if (!window.trialPanel()->selectTask("drinking")) {
    std::fprintf(stderr, "no drinking task\n");
    return 1;
  }

  int finished = 0;
  double trials_s = 0.0;  // bedside time of the trials
  double rssAfterFirst = 0.0;
  QObject::connect(&window.trialSession(), &gui::TrialController::trialFinished,
                   [&](const trials::TrialRecord& record) {
                     ++finished;
                     trials_s += static_cast<double>(record.samples.size()) * kSamplePeriod;
                     if (finished == 1) {
                       rssAfterFirst = bench::residentMiB();
                     }
                   });
  int started = 0;
  int resets = 0;  // therapist resets after a trial that ended in the safe state
  while (setup_s + trials_s < session_s) {
    if (finished == started) {
      auto& trials = window.trialSession();
      if (!trials.canRun()) {
        // A trial that ended in the safe state (a fault the session met) needs the therapist's reset,
        // as at the bedside; the next trial starts after it.
        window.controller().therapistReset();
        ++resets;
        if (!tools::ScriptedTherapist::waitFor([&] { return trials.canRun(); }, 10.0)) {
          std::fprintf(stderr, "trial %d cannot start (last outcome %s, emergency stop %d)\n", started + 1,
                       trials.trials().empty() ? "none" : trials::name(trials.trials().back().outcome),
                       int(window.controller().emergencyStopRaised()));
          return 1;
        }
      }
      // The Run button is enabled once the panel has taken in the last trial (and its recording closed).
      QPushButton* run = window.trialPanel()->runButton();
      if (!tools::ScriptedTherapist::waitFor([&] { return run->isEnabled(); }, 10.0)) {
        std::fprintf(stderr, "trial %d: the Run button stays disabled\n", started + 1);
        return 1;
      }
      QTest::mouseClick(run, Qt::LeftButton);
      ++started;
      if (!trials.running()) {
        std::fprintf(stderr, "trial %d did not start: %s\n", started,
                     qPrintable(window.statusBar()->currentMessage()));
        return 1;
      }
    }
    QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
  }
  probe.stop();
  app.stopMeasuring();
  const double wall_s = static_cast<double>(wall.elapsed()) * 1e-3;
  const double rssEnd = bench::residentMiB();

  int completed = 0;
  QStringList outcomes;
  for (const auto& t : window.trialSession().trials()) {
    completed += t.outcome == trials::TrialOutcome::Completed;
    if (t.outcome != trials::TrialOutcome::Completed) {
      outcomes << QString("trial %1 %2").arg(t.trial).arg(trials::name(t.outcome));
    }
  }
  std::printf(
      "simulated session, subject %s, fast mode %gx (virtual clock), platform %s, gaze screen %s, "
      "recorded into SQLite\n",
      qPrintable(options.subject), options.fast_factor, qPrintable(QGuiApplication::platformName()),
      gaze ? "shown" : "hidden");
  std::printf(
      "bedside time: %.0f s (set-up %.0f s + %d trials %.0f s, %d completed); wall time %.1f s "
      "(set-up %.1f s)\n",
      setup_s + trials_s, setup_s, finished, trials_s, completed, wall_s, setupWall_s);
  std::printf("not completed: %s; therapist resets: %d\n",
              outcomes.isEmpty() ? "none" : qPrintable(outcomes.join(", ")), resets);
  std::printf(
      "resident memory: start %.1f MiB, after set-up %.1f MiB, after trial 1 %.1f MiB, end %.1f MiB "
      "(end - after trial 1: %+.1f MiB over %d trials)\n",
      rssStart, rssAfterSetup, rssAfterFirst, rssEnd, rssEnd - rssAfterFirst, finished - 1);
  bench::printEventLoopReport(probe, app, probe_ms);
  return 0;
}
