// The gaze screen on a real eye-tracker path (docs/REALTIME_GAZE_TRACKING.md 2.3): the main window with a
// Pupil Core client against the fake Pupil, gaze on START selects it, and when Pupil vanishes while the
// selection waits for confirmation the selection is cancelled, the status bar says so, and the emergency
// icon still stops the arm with a mouse click.
#include "app/backends/gaze_spec.h"
#include "app/gui/main_window.h"
#include "engine/gaze/gaze_layout.h"
#include "tests/support/fake_pupil.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"

#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;

class TstGazeTracker : public QObject {
  Q_OBJECT
 private slots:
  void losingPupilMidSelectionCancelsItAndSaysSo() {
    QTemporaryDir dir;
    settings::AppSettings settings(std::make_unique<QSettings>(dir.filePath("s.ini"), QSettings::IniFormat));
    auto fake = std::make_unique<testing::FakePupil>();
    auto source = backends::makeGazeSource("pupil:tcp://127.0.0.1:" + std::to_string(fake->remotePort()));
    QVERIFY2(source, source ? "" : source.error().c_str());
    gui::BedsideOptions options;
    gui::MainWindow window(settings, options, support::simulatedFor(options));
    window.setGazeSource(source.value().get());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.showGazeScreen();
    GazeScreen& screen = *window.gazeScreen();
    QCOMPARE(screen.state(), gaze::SelectionState::Standby);

    // Pupil's norm_pos has its origin bottom left: START's centre, flipped.
    const gaze::Rect& start = gaze::kStartRect;
    const double x = start.x + start.w / 2, y = 1.0 - (start.y + start.h / 2);
    QVERIFY(QTest::qWaitFor(
        [&] {
          fake->publish("surfaces.screen",
                        testing::FakePupil::surfacePayload("screen", {{fake->pupilTime(), x, y, 0.95, true}}));
          QTest::qWait(20);
          return screen.state() == gaze::SelectionState::ConfirmingStart;
        },
        10000));
    QVERIFY(window.statusBar()->currentMessage().contains("tracking"));

    fake.reset();  // Pupil Capture quits while the user is asked to confirm
    QTRY_COMPARE_WITH_TIMEOUT(screen.state(), gaze::SelectionState::Standby, 5000);
    QVERIFY2(window.statusBar()->currentMessage().contains("selection was cancelled"),
             qPrintable(window.statusBar()->currentMessage()));

    QVERIFY(!window.controller().emergencyStopRaised());
    QTest::mouseClick(&screen, Qt::LeftButton, {}, screen.targetRect(gaze::kEmergencyId).center());
    QVERIFY(window.controller().emergencyStopRaised());
  }
};

QTEST_MAIN(TstGazeTracker)
#include "tst_gaze_tracker.moc"
