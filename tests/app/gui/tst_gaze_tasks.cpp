// The gaze screen chooses the task (Klauer et al. 2014, 2.1): with no trial running, START opens the
// workspace, and the confirmed object there starts the task that goes to it, with the user's START
// already given. Gaze is fed as a tracker backend would (normalised samples at 50 Hz).
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/task_files/task_library.h"
#include "engine/gaze/gaze_layout.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"

#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using reachstim::gui::MainWindow;

class TstGazeTasks : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString calibration_;
  double now_ = 0.0;

  // Looks at the middle of `rect` (normalised) for `seconds`, 50 Hz.
  void look(GazeScreen& screen, const QRectF& rect, double seconds) {
    const QPointF centre = rect.center();
    for (int i = 0; i < qRound(seconds / 0.02); ++i) {
      now_ += 0.02;
      screen.feedGaze(now_, centre, true);
    }
  }
  static QRectF rectOf(const gaze::Rect& r) { return {r.x, r.y, r.w, r.h}; }
  static QRectF workspaceRect(const QString& id) {
    for (const auto& item : GazeScreen::placeholderWorkspace()) {
      if (item.id == id) {
        return item.rect;
      }
    }
    return {};
  }

  // START, confirm, the target, confirm: the whole choice by gaze.
  void choose(GazeScreen& screen, const QString& target, double dwell_s) {
    look(screen, rectOf(gaze::kStartRect), dwell_s + 0.3);
    QCOMPARE(screen.state(), gaze::SelectionState::ConfirmingStart);
    look(screen, rectOf(gaze::kConfirmRect), dwell_s + 0.3);
    QCOMPARE(screen.state(), gaze::SelectionState::Workspace);
    look(screen, workspaceRect(target), dwell_s + 0.3);
    QCOMPARE(screen.state(), gaze::SelectionState::ConfirmingTarget);
    look(screen, rectOf(gaze::kConfirmRect), dwell_s + 0.3);
  }

  // The main window on the virtual patient (fast mode), its gaze screen open and fed by samples, with
  // the headless set-up loaded or none.
  struct Screen {
    std::unique_ptr<settings::AppSettings> settings;
    std::unique_ptr<MainWindow> window;
  };
  Screen open(const QString& name, double factor, bool withSetUp) {
    Screen s;
    s.settings = std::make_unique<settings::AppSettings>(
        std::make_unique<QSettings>(dir_.filePath(name + ".ini"), QSettings::IniFormat));
    gui::BedsideOptions options;
    options.mode = settings::RunMode::Fast;
    options.fast_factor = factor;
    s.window = std::make_unique<MainWindow>(*s.settings, options, support::simulatedFor(options));
    s.window->show();
    if (!QTest::qWaitForWindowExposed(s.window.get()) ||
        (withSetUp && !s.window->setupTab()->loadCalibration(calibration_).ok())) {
      return {};
    }
    s.window->showGazeScreen();
    s.window->gazeScreen()->setPointerAsGaze(false);
    return s;
  }

 private slots:
  void initTestCase() {
    sim::SubjectParams subject = *sim::subjectPreset("S1");
    auto patient = sim::VirtualPatient::create(subject);
    QVERIFY(patient.ok());
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(**patient));
    QVERIFY(setup.ok());
    calibration_ = dir_.filePath("calibration.json");
    QVERIFY(bedside::writeCalibrationFile(calibration_, *setup).ok());
  }

  void everyWorkspaceChoiceStartsATask() {
    QCOMPARE(task_files::taskForGazeTarget("cup"), QString("drinking"));
    QCOMPARE(task_files::taskForGazeTarget("item"), QString("move_object"));
    QCOMPARE(task_files::taskForGazeTarget("alarm_button"), QString("alarm_button"));
    QCOMPARE(task_files::taskForGazeTarget("body_spot"), QString("touch_body_spot"));
    QCOMPARE(task_files::taskForGazeTarget("rest"), QString("return_to_rest"));
    QCOMPARE(task_files::taskForGazeTarget("mouth"), QString());  // drinking goes there, but not first
    QCOMPARE(task_files::taskForGazeTarget("nothing"), QString());
    for (const auto& item : GazeScreen::placeholderWorkspace()) {
      QVERIFY2(!task_files::taskForGazeTarget(item.id).isEmpty(), qPrintable(item.id));
    }
  }

  void theCupChosenByGazeRunsDrinking() {
    Screen s = open("cup", 10.0, true);
    QVERIFY(s.window);
    MainWindow& window = *s.window;
    GazeScreen& screen = *window.gazeScreen();
    auto& trials = window.trialSession();
    QVERIFY(!trials.running());

    choose(screen, "cup", s.settings->gazeDwellSeconds());
    QVERIFY(trials.running());
    QVERIFY(!trials.status().simulated_user);
    // The task's START question is answered for the user: the first movement (above the cup) begins.
    QVERIFY(QTest::qWaitFor([&] { return trials.status().movement == 0; }, 20000));
    QCOMPARE(trials.status().task, tasks::TaskState::WaitingForMover);
    trials.abort();
    QVERIFY(QTest::qWaitFor([&] { return !trials.running(); }, 20000));
  }

  void restChosenByGazeReturnsTheArm() {
    Screen s = open("rest", 0.0, true);
    QVERIFY(s.window);
    MainWindow& window = *s.window;
    auto& trials = window.trialSession();
    choose(*window.gazeScreen(), "rest", s.settings->gazeDwellSeconds());
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 30000));
    QCOMPARE(int(trials.trials().front().outcome), int(trials::TrialOutcome::Completed));
    QCOMPARE(trials.trials().front().task, std::string("return_to_rest"));
    QCOMPARE(trials.trials().front().movements.size(), std::size_t(1));
  }

  void withoutASetUpTheChoiceSaysWhy() {
    Screen s = open("none", 20.0, false);
    QVERIFY(s.window);
    MainWindow& window = *s.window;
    choose(*window.gazeScreen(), "cup", s.settings->gazeDwellSeconds());
    QVERIFY(!window.trialSession().running());
    QVERIFY(window.statusBar()->currentMessage().startsWith("Not started"));
    QCOMPARE(window.gazeScreen()->state(), gaze::SelectionState::Standby);  // back to START
  }
};

QTEST_MAIN(TstGazeTasks)
#include "tst_gaze_tasks.moc"
