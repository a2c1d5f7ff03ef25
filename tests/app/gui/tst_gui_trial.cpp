// A full drinking task run from the GUI (fast mode, the simulated user answering) produces the same report
// as the headless trial for the same subject and seed. The comparison is made exact by construction:
//   - the same SetupResult: one set-up is run headless, written to calibration.json, and both sides read
//     that file back (the GUI through its own load path);
//   - the same patient state: both start from a freshly created virtual patient with the same subject
//     preset and seed, and the GUI runs nothing on it before the trial;
//   - the same clock: the GUI's fast mode ticks a virtual clock (index x 40 ms) from 0 at the trial's start,
//     exactly as the headless VirtualClockRunner, with the same tick order (ArmSystem tick, patient advance,
//     then the user's answer) and the same answer timing.
// Then movements.csv, timeseries.csv and events.csv must be byte-identical.
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/bedside/headless_trial.h"
#include "app/gui/bedside_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/results_panel.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "app/reports/trial_files.h"
#include "app/task_files/task_library.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/arm_view/arm_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <map>

using namespace reachstim;
using reachstim::gui::MainWindow;

namespace {

constexpr std::uint64_t kSeed = 1;

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

std::unique_ptr<sim::VirtualPatient> freshPatient() {
  sim::SubjectParams subject = *sim::subjectPreset("S1");
  subject.seed = kSeed;
  auto created = sim::VirtualPatient::create(subject);
  return created ? std::move(created.value()) : nullptr;
}

}  // namespace

class TstGuiTrial : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString calibration_;

 private slots:
  void initTestCase() {
    auto patient = freshPatient();
    QVERIFY(patient);
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(*patient));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    calibration_ = dir_.filePath("calibration.json");
    QVERIFY(bedside::writeCalibrationFile(calibration_, *setup).ok());
  }

  void drinkingFromTheGuiMatchesTheHeadlessTrial() {
    // Headless reference.
    auto setup = bedside::readCalibrationFile(calibration_);
    QVERIFY(setup.ok());
    auto task = task_files::loadTaskResource("drinking");
    QVERIFY(task.ok());
    auto patient = freshPatient();
    bedside::HeadlessTrialOptions options;
    options.subject = "S1";
    options.trial = 1;
    options.seed = kSeed;
    std::array<double, 2> intensities{0, 0};
    auto headless = bedside::runHeadlessTrial(backends::simulatedBackends(*patient), *setup, *task, options,
                                               intensities);
    QVERIFY(headless.ok());
    QCOMPARE(int(headless->outcome), int(trials::TrialOutcome::Completed));
    const QString reference = dir_.filePath("headless");
    QVERIFY(QDir().mkpath(reference));
    const std::vector<trials::TrialRecord> trials{*headless};
    QVERIFY(reports::writeMovementsCsv(reference + "/movements.csv", trials, nullptr));
    QVERIFY(reports::writeTimeseriesCsv(reference + "/timeseries.csv", trials, nullptr));
    QVERIFY(reports::writeEventsCsv(reference + "/events.csv", trials, nullptr));

    // The GUI: load the same calibration.json, choose drinking, run with the simulated user, export.
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("gui.ini"), QSettings::IniFormat));
    settings.setExportDirectory(dir_.filePath("gui"));
    gui::BedsideOptions session;
    session.subject = "S1";
    session.seed = kSeed;
    session.mode = settings::RunMode::Fast;
    session.fast_factor = 0.0;  // as fast as the simulation goes (the GUI still drains every record)
    MainWindow window(settings, session, support::simulatedFor(session));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::kTrialTab));
    gui::TrialPanel* panel = window.trialPanel();
    panel->selectTask("drinking");
    QVERIFY(panel->simulatedUserBox()->isChecked());
    QSignalSpy finished(&window.trialSession(), &gui::TrialController::trialFinished);
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    finished.wait(60000);
    QVERIFY(!finished.isEmpty());
    QCOMPARE(window.trialSession().activity()->telemetryDropped(), std::uint64_t(0));

    gui::ResultsPanel* results = window.resultsPanel();
    QCOMPARE(results->table()->rowCount(), 8);
    QCOMPARE(results->table()->item(3, 2)->text(), QString("mouth"));
    QCOMPARE(int(window.trialSession().trials().front().outcome), int(trials::TrialOutcome::Completed));
    QTest::mouseClick(results->exportButton(), Qt::LeftButton);
    QVERIFY(!results->lastExportDir().isEmpty());
    for (const char* file : {"movements.csv", "timeseries.csv", "events.csv"}) {
      const QByteArray gui = contents(results->lastExportDir() + "/" + file);
      const QByteArray expected = contents(reference + "/" + file);
      QVERIFY2(!expected.isEmpty() && gui == expected, file);
    }
  }

  // Pause lets the running movement finish, then holds at the next question with nothing stimulated and
  // every brake locked; Resume continues to the end.
  void pauseHoldsAtTheNextQuestion() {
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("pause.ini"), QSettings::IniFormat));
    gui::BedsideOptions session;
    session.mode = settings::RunMode::Fast;
    session.fast_factor = 10.0;
    MainWindow window(settings, session, support::simulatedFor(session));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    gui::TrialPanel* panel = window.trialPanel();
    panel->selectTask("drinking");
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    auto& trials = window.trialSession();
    QVERIFY(QTest::qWaitFor([&] { return trials.status().movement == 0; }, 20000));  // above the cup
    QTest::mouseClick(panel->pauseButton(), Qt::LeftButton);
    QVERIFY(trials.paused());
    // Movements 1 and 2 end, then the hand action (grasp the cup) is asked and not answered.
    QVERIFY(QTest::qWaitFor([&] { return trials.status().question == tasks::Question::HandAction; }, 30000));
    const auto& records = trials.activity()->log().telemetry;
    const std::size_t heldFrom = records.size();
    QVERIFY(QTest::qWaitFor([&] { return records.size() > heldFrom + 50; }, 10000));  // 2 s held
    QCOMPARE(trials.status().question, tasks::Question::HandAction);
    QCOMPARE(trials.movements().size(), std::size_t(2));
    for (std::size_t i = heldFrom; i < records.size(); ++i) {
      QCOMPARE(records[i].charge_uC, MuscleArray{});
      QVERIFY(records[i].brakes_locked[0] && records[i].brakes_locked[1] && records[i].brakes_locked[2]);
    }
    QTest::mouseClick(panel->pauseButton(), Qt::LeftButton);  // resume
    QVERIFY(!trials.paused());
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 60000));
    QCOMPARE(int(trials.trials().front().outcome), int(trials::TrialOutcome::Completed));
    QCOMPARE(trials.trials().front().movements.size(), std::size_t(8));
  }

  // The arm view shows where the running movement takes the hand, and nothing between movements: the
  // target drawn during movement i is the hand position of the mover's joint targets, which the report
  // gives as movement i's target (the commanded position, or the taught pose's hand position).
  void armViewShowsTheMovementTarget() {
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("target.ini"), QSettings::IniFormat));
    gui::BedsideOptions session;
    session.mode = settings::RunMode::Fast;
    session.fast_factor = 10.0;  // slow enough that every movement spans several 30 Hz status updates
    MainWindow window(settings, session, support::simulatedFor(session));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    window.trialPanel()->selectTask("drinking");
    auto& trials = window.trialSession();
    std::map<int, Eigen::Vector3d> shown;  // movement ordinal -> last target drawn while it ran
    int idleWithTarget = 0;
    int idleChecks = 0;
    QObject::connect(&window.controller(), &gui::BedsideController::statusChanged, &window, [&] {
      const auto& target = window.armView()->target();
      const bedside::TrialStatus status = trials.status();
      if (status.moving && target) {
        shown[status.movement] = *target;
      } else if (!status.moving) {
        ++idleChecks;
        idleWithTarget += target.has_value();
      }
    });
    QTest::mouseClick(window.trialPanel()->runButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return !trials.trials().empty(); }, 60000));
    const auto& movements = trials.trials().front().movements;
    QCOMPARE(movements.size(), std::size_t(8));
    QCOMPARE(shown.size(), movements.size());
    for (const auto& [movement, target] : shown) {
      const double distance = (target - movements[static_cast<std::size_t>(movement)].target_g).norm();
      QVERIFY2(distance < 0.005,
               qPrintable(
                   QString("movement %1: target drawn %2 m from the report's").arg(movement).arg(distance)));
    }
    QVERIFY(idleChecks > 0);
    QCOMPARE(idleWithTarget, 0);
  }
};

QTEST_MAIN(TstGuiTrial)
#include "tst_gui_trial.moc"
