// The GUI's fault drill (Training > Fault drill...) on the virtual patient: a fault armed through the
// menu's form reaches the devices through the same FaultDrill and FaultSchedule as `trial --fault`, during
// a wizard step as during a trial, and ends in the safe state (no charge, every brake locked) with the
// cause in the header. On a backend that cannot break on request the menu entry is disabled.
#include "app/backends/simulated_backends.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/simulated_setup.h"
#include "app/gui/bedside_controller.h"
#include "app/gui/device_status.h"
#include "app/gui/fault_drill_dialog.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_tab.h"
#include "app/gui/trial_controller.h"
#include "app/gui/trial_panel.h"
#include "tests/support/simulated_bedside.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using reachstim::gui::MainWindow;

namespace {

constexpr int kWaitMs = 30000;

bool stimulating(const bedside::ActivityLog& log) {
  if (log.telemetry.empty()) {
    return false;
  }
  const auto& q = log.telemetry.back().charge_uC;
  return std::any_of(q.begin(), q.end(), [](double c) { return c > 0.0; });
}

// The first stop event (safety fault or emergency stop) at or after `from_s`, or null.
const Event* firstStop(const bedside::ActivityLog& log, double from_s) {
  for (const Event& e : log.events) {
    if ((e.kind == EventKind::SafetyFault || e.kind == EventKind::EmergencyStop) && e.time_s >= from_s) {
      return &e;
    }
  }
  return nullptr;
}

// Every record from one tick after `stop_s` on: no charge, every brake locked; and there are `atLeast`.
QString unsafeRecord(const bedside::ActivityLog& log, double stop_s, int atLeast) {
  int checked = 0;
  for (const TelemetryRecord& r : log.telemetry) {
    if (r.time_s < stop_s + kSamplePeriod - 1e-9) {
      continue;
    }
    ++checked;
    const bool noCharge =
        std::all_of(r.charge_uC.begin(), r.charge_uC.end(), [](double c) { return c == 0.0; });
    const bool locked = r.brakes_locked[0] && r.brakes_locked[1] && r.brakes_locked[2];
    if (!noCharge || !locked) {
      return QString("at %1 s (stop at %2 s): charge %3 %4 %5 %6, brakes %7%8%9")
          .arg(r.time_s)
          .arg(stop_s)
          .arg(r.charge_uC[0])
          .arg(r.charge_uC[1])
          .arg(r.charge_uC[2])
          .arg(r.charge_uC[3])
          .arg(r.brakes_locked[0])
          .arg(r.brakes_locked[1])
          .arg(r.brakes_locked[2]);
    }
  }
  return checked >= atLeast ? QString() : QString("only %1 records after the stop").arg(checked);
}

gui::FaultDrillDialog* openDrill(MainWindow& window) {
  QAction* action = window.faultDrillAction();
  if (!action || !action->isEnabled()) {
    return nullptr;
  }
  action->trigger();
  return window.faultDrillDialog();
}

}  // namespace

class TstFaultDrillMenu : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString calibration_;

  gui::BedsideOptions fastSession() const {
    gui::BedsideOptions session;
    session.mode = settings::RunMode::Fast;
    session.fast_factor = 10.0;
    return session;
  }

 private slots:
  void initTestCase() {
    sim::SubjectParams subject = *sim::subjectPreset("S1");
    auto patient = sim::VirtualPatient::create(subject);
    QVERIFY(patient);
    auto setup = bedside::runSimulatedSetup(backends::simulatedBackends(**patient));
    QVERIFY2(setup.ok(), setup.ok() ? "" : setup.error().c_str());
    calibration_ = dir_.filePath("calibration.json");
    QVERIFY(bedside::writeCalibrationFile(calibration_, *setup).ok());
  }

  // The emergency stop armed "now" while the wizard's threshold ramp stimulates the biceps: the ramp ends
  // in the safe state with the cause named; repairing and the therapist's reset leave it.
  void estopDuringTheThresholdRamp() {
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("estop.ini"), QSettings::IniFormat));
    MainWindow window(settings, fastSession(), support::simulatedFor(fastSession()));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    gui::SetupController& setup = window.setupSession();
    setup.enterThresholds();
    const int biceps = static_cast<int>(index(Muscle::Biceps));
    setup.placeArmForMuscle(biceps);
    const auto& controller = window.controller();
    // The ramp starts once the hands have placed the arm (refused while they are busy).
    QVERIFY(QTest::qWaitFor(
        [&] {
          if (stimulating(controller.current()->log())) {
            return true;
          }
          setup.startRamp(biceps);
          return false;
        },
        kWaitMs));

    gui::FaultDrillDialog* drill = openDrill(window);
    QVERIFY(drill);
    QVERIFY(drill->selectKind("estop"));
    drill->delayBox()->setValue(0.0);
    QCOMPARE(drill->faultText(), QString("estop@0"));
    const auto& log = controller.current()->log();
    const double armedAt = log.telemetry.back().time_s;
    QTest::mouseClick(drill->armButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return window.devicePanel()->health().latched; }, kWaitMs));
    const Event* stop = firstStop(log, armedAt);
    QVERIFY(stop);
    QCOMPARE(int(stop->kind), int(EventKind::EmergencyStop));
    const double stop_s = stop->time_s;
    QVERIFY(QTest::qWaitFor([&] { return log.telemetry.back().time_s > stop_s + 1.0; }, kWaitMs));
    const QString unsafe = unsafeRecord(log, stop_s, 20);
    QVERIFY2(unsafe.isEmpty(), qPrintable(unsafe));
    QVERIFY2(window.devicePanel()->safetyText().contains("emergency stop"),
             qPrintable(window.devicePanel()->safetyText()));
    QVERIFY2(drill->logText().contains("Injected: estop"), qPrintable(drill->logText()));

    QTest::mouseClick(drill->repairButton(), Qt::LeftButton);
    window.controller().therapistReset();
    QVERIFY(QTest::qWaitFor([&] { return !window.devicePanel()->health().latched; }, kWaitMs));
  }

  // A brake that fails open, armed during a trial: the trial ends in the safe state, the stop names the
  // brake, and everything after it is without charge with every brake commanded locked.
  void brakeOpenDuringATrial() {
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("brake.ini"), QSettings::IniFormat));
    MainWindow window(settings, fastSession(), support::simulatedFor(fastSession()));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.setupTab()->loadCalibration(calibration_).ok());
    gui::TrialPanel* panel = window.trialPanel();
    QVERIFY(panel->selectTask("drinking"));
    QSignalSpy finished(&window.trialSession(), &gui::TrialController::trialFinished);
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    auto& trials = window.trialSession();
    QVERIFY(QTest::qWaitFor([&] { return trials.status().moving; }, kWaitMs));

    gui::FaultDrillDialog* drill = openDrill(window);
    QVERIFY(drill);
    QVERIFY(drill->selectKind("brake_open"));
    QVERIFY(drill->selectJoint("theta_u"));
    drill->delayBox()->setValue(0.5);
    QCOMPARE(drill->faultText(), QString("brake_open:theta_u@0.5"));
    const auto& log = trials.activity()->log();
    const double armedAt = log.telemetry.back().time_s;
    QTest::mouseClick(drill->armButton(), Qt::LeftButton);
    QVERIFY2(drill->logText().contains("Armed: brake_open:theta_u, in 0.5 s"), qPrintable(drill->logText()));
    QVERIFY(finished.wait(kWaitMs) || !finished.isEmpty());
    QCOMPARE(int(trials.trials().back().outcome), int(trials::TrialOutcome::EmergencyStop));
    const Event* stop = firstStop(log, armedAt + 0.5 - 1e-9);
    QVERIFY(stop);
    QVERIFY2(QString(stop->detail.data()).contains("theta_u brake does not hold"), stop->detail.data());
    const double stop_s = stop->time_s;
    // The trial's record ends at the stop; the activity goes on holding the arm, and its records show how.
    QVERIFY(QTest::qWaitFor([&] { return log.telemetry.back().time_s > stop_s + 1.0; }, kWaitMs));
    const QString unsafe = unsafeRecord(log, stop_s, 25);
    QVERIFY2(unsafe.isEmpty(), qPrintable(unsafe));
    QVERIFY(QTest::qWaitFor([&] { return window.devicePanel()->health().latched; }, kWaitMs));
    QVERIFY2(window.devicePanel()->safetyText().contains("theta_u brake does not hold"),
             qPrintable(window.devicePanel()->safetyText()));
  }

  // Devices that cannot break on request (the bundle without the FaultDrill capability, as hardware
  // is): the menu entry is there but disabled, and the controller refuses a drill with the reason.
  void disabledWithoutAFaultDrill() {
    gui::BedsideOptions session;  // real time: no simulated world to run faster
    bedside::Backends devices = support::simulatedFor(session);
    devices.faults = nullptr;
    devices.clock = nullptr;
    devices.hands = nullptr;
    devices.cues = nullptr;
    devices.objects = nullptr;
    settings::AppSettings settings(
        std::make_unique<QSettings>(dir_.filePath("hw.ini"), QSettings::IniFormat));
    MainWindow window(settings, session, std::move(devices));
    QVERIFY(window.faultDrillAction());
    QVERIFY(!window.faultDrillAction()->isEnabled());
    window.faultDrillAction()->trigger();
    QVERIFY(!window.faultDrillDialog());
    auto refused = window.controller().armFault("estop@0");
    QVERIFY(!refused);
    QVERIFY2(QString::fromStdString(refused.error()).contains("virtual patient"), refused.error().c_str());

    MainWindow simulated(settings, fastSession(), support::simulatedFor(fastSession()));
    QVERIFY(simulated.faultDrillAction()->isEnabled());
  }
};

QTEST_MAIN(TstFaultDrillMenu)
#include "tst_fault_drill_menu.moc"
