// reachstim-screenshots DIR: takes a PNG of each screen of the clinician's application on the virtual
// patient (fast mode), with a scripted therapist going through the set-up and a drinking trial, for the
// README. Run it on a real display server for real fonts:
//   xvfb-run -s "-screen 0 1600x1000x24" build/bin/reachstim-screenshots docs/screenshots
#include "app/gui/main_window.h"
#include "app/gui/results_panel.h"
#include "app/gui/scripted_therapist.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_panel.h"
#include "app/gui/trial_session.h"
#include "widgets/gaze/gaze_screen.h"
#include "widgets/indicators/emergency_stop_button.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QPixmap>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cstdio>
#include <set>
#include <string>

using reachstim::MainWindow;
using reachstim::gui::ScriptedTherapist;

namespace {

bool save(QWidget& widget, const QDir& dir, const QString& name) {
  ScriptedTherapist::waitFor([] { return false; },
                             0.05);  // the plots' queued replot; short, the ramp goes on
  const QString path = dir.filePath(name + ".png");
  const bool ok = widget.grab().save(path);
  std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "FAILED", qPrintable(path));
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: reachstim-screenshots DIR\n");
    return 2;
  }
  const QDir out(QString::fromLocal8Bit(argv[1]));
  if (!QDir().mkpath(out.path())) {
    std::fprintf(stderr, "cannot create %s\n", argv[1]);
    return 1;
  }
  QTemporaryDir scratch;  // settings and exported files of this run only
  reachstim::settings::AppSettings settings(
      std::make_unique<QSettings>(scratch.filePath("settings.ini"), QSettings::IniFormat));
  settings.setExportDirectory(scratch.filePath("export"));
  reachstim::gui::SessionOptions options;
  options.mode = reachstim::settings::RunMode::Fast;
  options.fast_factor = 10.0;
  MainWindow window(settings, options);
  window.resize(1600, 1000);
  window.show();
  ScriptedTherapist::waitFor([] { return false; }, 0.5);
  save(window, out, "01_main_window");

  std::set<std::string> taken;
  const std::pair<const char*, const char*> moments[] = {
      {"thresholds_ramping", "02_wizard_thresholds"}, {"poses_half", "03_wizard_poses"},
      {"poses_fit", "04_wizard_poses_fit"},           {"shoulder_identified", "05_wizard_shoulder"},
      {"teach_in_done", "06_wizard_teach_in"},        {"summary", "07_wizard_summary"},
  };
  ScriptedTherapist therapist(*window.setupTab()->wizard(), {}, [&](const char* name) {
    for (const auto& [moment, file] : moments) {
      if (std::string(moment) == name && taken.insert(name).second) {
        save(window, out, file);
      }
    }
  });
  if (auto done = therapist.runSetup(); !done) {
    std::fprintf(stderr, "set-up failed: %s\n", done.error().c_str());
    return 1;
  }

  reachstim::gui::TrialPanel* panel = window.trialPanel();
  panel->taskCombo()->setCurrentText("drinking");
  panel->runButton()->click();
  auto& trials = window.trialSession();
  ScriptedTherapist::waitFor([&] { return trials.status().movement >= 3; }, 60.0);
  ScriptedTherapist::waitFor([] { return false; }, 1.0);
  save(window, out, "08_trial_running");
  ScriptedTherapist::waitFor([&] { return !trials.trials().empty(); }, 120.0);
  window.tabs()->setCurrentIndex(MainWindow::kResultsTab);
  save(window, out, "09_results");

  window.showGazeScreen();
  window.gazeScreen()->resize(1024, 640);
  save(*window.gazeScreen(), out, "10_gaze_screen");
  window.gazeScreen()->close();

  window.tabs()->setCurrentIndex(MainWindow::kTrialTab);
  window.findChild<reachstim::EmergencyStopButton*>("emergencyStop")->click();
  ScriptedTherapist::waitFor([] { return false; }, 0.5);
  save(window, out, "11_emergency_stop");
  return 0;
}
