// reachstim-screenshots DIR: takes a PNG of each screen of the clinician's application on the virtual
// patient (fast mode), with a scripted therapist going through the set-up and a drinking trial, for the
// README. Two earlier sessions of the patient are recorded headless first (a week apart) so that the
// progress tab has a history. Run it on a real display server for real fonts:
//   xvfb-run -s "-screen 0 1600x1000x24" build/bin/reachstim-screenshots docs/screenshots
#include "app/backends/backend_factory.h"
#include "app/cli/trial_runner.h"
#include "app/gui/main_window.h"
#include "app/gui/progress_tab.h"
#include "app/gui/recording_panel.h"
#include "app/gui/results_panel.h"
#include "app/gui/session_dialog.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "app/task_files/task_library.h"
#include "tools/scripted_therapist/scripted_therapist.h"
#include "widgets/gaze/gaze_screen.h"
#include "widgets/indicators/emergency_stop_button.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QLineEdit>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cstdio>
#include <set>
#include <string>

using reachstim::gui::MainWindow;
using reachstim::tools::ScriptedTherapist;

namespace {

bool save(QWidget& widget, const QDir& dir, const QString& name) {
  ScriptedTherapist::waitFor([] { return false; },
                             0.05);  // the plots' queued replot; short, the ramp goes on
  const QString path = dir.filePath(name + ".png");
  const bool ok = widget.grab().save(path);
  std::fprintf(stderr, "%s %s\n", ok ? "wrote" : "FAILED", qPrintable(path));
  return ok;
}

// Two sessions of `code`, 14 and 7 days ago, a drinking trial each, as `reachstim-cli trial --db --patient`
// records them.
reachstim::Result<bool> recordEarlierSessions(const QString& database, const QString& code) {
  auto subject = reachstim::sim::subjectPreset("S1");
  auto task = reachstim::task_files::loadTaskResource("drinking");
  if (!subject || !task) {
    return reachstim::Error{!subject ? subject.error() : task.error()};
  }
  for (int daysAgo : {14, 7}) {
    reachstim::cli::TrialRunOptions run;
    run.seed = static_cast<std::uint64_t>(daysAgo);
    run.database = database;
    run.patient = code;
    run.session_date = QDate::currentDate().addDays(-daysAgo);
    if (auto done = reachstim::cli::runSubject(*subject, *task, run); !done) {
      return reachstim::Error{done.error()};
    }
  }
  return true;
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
  reachstim::gui::BedsideOptions options;
  options.mode = reachstim::settings::RunMode::Fast;
  options.fast_factor = 10.0;
  options.database = scratch.filePath("reachstim.sqlite");
  const QString patientCode = "P-0042";
  if (auto earlier = recordEarlierSessions(options.database, patientCode); !earlier) {
    std::fprintf(stderr, "earlier sessions: %s\n", earlier.error().c_str());
    return 1;
  }
  auto backends = reachstim::backends::makeBackends({"sim", options.subject.toStdString(), options.seed});
  if (!backends) {
    std::fprintf(stderr, "virtual patient: %s\n", backends.error().c_str());
    return 1;
  }
  MainWindow window(settings, options, std::move(backends.value()));
  window.resize(1600, 1000);
  window.show();
  ScriptedTherapist::waitFor([] { return false; }, 0.5);
  save(window, out, "01_main_window");

  reachstim::gui::RecordingPanel* recording = window.recordingPanel();
  recording->sessionButton()->click();
  reachstim::gui::SessionDialog* dialog = recording->sessionDialog();
  dialog->codeEdit()->setText(patientCode);
  dialog->therapistEdit()->setText("A. Therapist");
  dialog->exoskeletonEdit()->setPlainText("spring 3, forearm strap 2");
  dialog->electrodeEdit()->setPlainText("5x5 cm; anterior deltoid on the motor point");
  save(*dialog, out, "12_session_dialog");
  dialog->findChild<QPushButton*>("startSession")->click();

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
  panel->selectTask("drinking");
  panel->runButton()->click();
  auto& trials = window.trialSession();
  ScriptedTherapist::waitFor([&] { return trials.status().movement >= 3; }, 60.0);
  ScriptedTherapist::waitFor([] { return false; }, 1.0);
  save(window, out, "08_trial_running");
  ScriptedTherapist::waitFor([&] { return !trials.trials().empty(); }, 120.0);
  window.tabs()->setCurrentIndex(MainWindow::kResultsTab);
  save(window, out, "09_results");

  window.tabs()->setCurrentIndex(MainWindow::kProgressTab);
  save(window, out, "13_progress");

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
