// The main window: the emergency stop is always visible, and its button, Space and Esc stop stimulation
// within one tick -- every telemetry record from the tick after the press on has zero charge and all brakes
// locked -- while a muscle is being stimulated, also with the focus on a wizard button. Geometry is restored
// from the settings.
#include "app/gui/bedside_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_tab.h"
#include "app/gui/setup_wizard.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"
#include "widgets/indicators/emergency_stop_button.h"
#include "widgets/wizard/threshold_page.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;

namespace {

bool safe(const TelemetryRecord& r) {
  return r.charge_uC == MuscleArray{} && r.brakes_locked[0] && r.brakes_locked[1] && r.brakes_locked[2];
}

}  // namespace

class TstMainWindow : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  std::unique_ptr<settings::AppSettings> settings(const QString& name) {
    auto s = std::make_unique<settings::AppSettings>(
        std::make_unique<QSettings>(dir_.filePath(name), QSettings::IniFormat));
    s->setExportDirectory(dir_.filePath("out"));
    return s;
  }

  static gui::BedsideOptions options(settings::RunMode mode) {
    gui::BedsideOptions o;
    o.mode = mode;
    o.fast_factor = 5.0;
    return o;
  }

  // Starts the medial deltoid's ramp from the wizard, presses the stop once it stimulates, checks the
  // records.
  void stopWhileRamping(settings::RunMode mode, const std::function<void(MainWindow&)>& press) {
    auto s = settings(QString("stop%1.ini").arg(int(mode)));
    MainWindow window(*s, options(mode), support::simulatedFor(options(mode)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    gui::SetupWizard* wizard = window.setupTab()->wizard();
    QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(wizard->currentId(), int(gui::SetupWizard::kThresholds));
    auto* start = wizard->thresholdPage()->findChild<QPushButton*>("startButton");
    QVERIFY(QTest::qWaitFor([&] { return start->isEnabled(); }, 10000));
    QTest::mouseClick(start, Qt::LeftButton);
    const auto& activity = window.controller().current();
    QVERIFY(QTest::qWaitFor(
        [&] { return activity->log().hasStatus && activity->log().status.thresholds.charge_uC > 0.3; },
        20000));
    start->setFocus();  // keys must work whatever has the focus

    press(window);
    const std::uint64_t pressed = window.lastStopTick();
    QVERIFY(pressed > 0);
    QVERIFY(QTest::qWaitFor([&] { return activity->log().telemetry.size() > pressed + 2; }, 5000));
    const auto& records = activity->log().telemetry;
    QVERIFY(records[pressed - 1].charge_uC[index(Muscle::DeltoidMedial)] > 0.0);  // it was stimulating
    for (std::size_t i = pressed; i < records.size(); ++i) {
      QVERIFY2(safe(records[i]), qPrintable(QString("tick %1, pressed at %2").arg(i).arg(pressed)));
    }
    QVERIFY(window.statusBar()->currentMessage().contains("Emergency stop"));
    QVERIFY(window.controller().emergencyStopRaised());
    // Only the therapist's reset leaves the safe state.
    auto* reset = window.findChild<QPushButton*>("resetButton");
    QVERIFY(QTest::qWaitFor([&] { return reset->isEnabled(); }, 2000));
    QTest::mouseClick(reset, Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return !window.controller().emergencyStopRaised(); }, 2000));
  }

 private slots:
  void opensWithEmergencyStopAndRestoresGeometry() {
    auto s = settings("geometry.ini");
    {
      MainWindow window(*s, options(settings::RunMode::RealTime),
                        support::simulatedFor(options(settings::RunMode::RealTime)));
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      auto* stop = window.findChild<EmergencyStopButton*>("emergencyStop");
      QVERIFY(stop && stop->isVisible());
      window.resize(1234, 789);
      window.close();
    }
    QVERIFY(!s->windowGeometry().isEmpty());
    MainWindow again(*s, options(settings::RunMode::RealTime),
                     support::simulatedFor(options(settings::RunMode::RealTime)));
    QCOMPARE(again.size(), QSize(1234, 789));
  }

  void buttonStopsWithinOneTickInRealTime() {
    stopWhileRamping(settings::RunMode::RealTime, [](MainWindow& w) {
      QTest::mouseClick(w.findChild<EmergencyStopButton*>("emergencyStop"), Qt::LeftButton);
    });
  }
  void spaceStopsWithinOneTickInRealTime() {
    stopWhileRamping(settings::RunMode::RealTime, [](MainWindow& w) { QTest::keyClick(&w, Qt::Key_Space); });
  }
  void gazeIconStopsWithinOneTickInFastMode() {
    stopWhileRamping(settings::RunMode::Fast, [](MainWindow& w) {
      w.showGazeScreen();
      QVERIFY(QTest::qWaitForWindowExposed(w.gazeScreen()));
      QTest::mouseClick(w.gazeScreen(), Qt::LeftButton, {}, w.gazeScreen()->targetRect("emergency").center());
      QVERIFY(w.controller().emergencyStopFlag().raisedBy(EStopSource::GazeIcon));
    });
  }
  void escapeStopsWithinOneTickInFastMode() {
    stopWhileRamping(settings::RunMode::Fast, [](MainWindow& w) {
      QTest::keyClick(w.setupTab()->wizard()->thresholdPage(), Qt::Key_Escape);
    });
  }
};

QTEST_MAIN(TstMainWindow)
#include "tst_main_window.moc"
