// GazeScreen driven by mouse moves under the offscreen platform, with a clock the test controls: the
// emergency icon sits in the top-left corner, is drawn and selectable in every state; a dwell on START
// asks for confirmation after the dwell time and not before; the whole START -> CONFIRM -> cup ->
// CONFIRM flow and a GO answer come out as signals.
#include "engine/gaze/gaze_layout.h"
#include "widgets/gaze/gaze_screen.h"

#include <QSignalSpy>
#include <QtTest>

using reachstim::GazeScreen;
using reachstim::gaze::SelectionState;

class TstGazeScreen : public QObject {
  Q_OBJECT

  double now_ = 0.0;

  void setUp(GazeScreen& screen) {
    now_ = 100.0;
    screen.setClock([this] { return now_; });
    reachstim::gaze::SelectionSettings s;
    s.dwell_s = 1.0;
    s.emergency_dwell_s = 0.4;
    screen.setSettings(s);
    screen.resize(1000, 600);
    screen.show();
    QVERIFY(QTest::qWaitForWindowExposed(&screen));
  }

  // Moves the pointer onto `id` and keeps it there for `seconds` of test time (50 Hz samples).
  void dwell(GazeScreen& screen, const QString& id, double seconds) {
    const QRect r = screen.targetRect(id);
    QVERIFY2(!r.isEmpty(), qPrintable(id));
    // Qt drops a move to where the pointer already is (a new screen, or after a Leave); arrive from 1 px off.
    QTest::mouseMove(&screen, r.center() + QPoint(1, 1));
    QTest::mouseMove(&screen, r.center());
    const int steps = qRound(seconds / 0.02);
    for (int i = 0; i < steps; ++i) {
      now_ += 0.02;
      screen.pollPointer();
    }
  }

  static bool drawnRed(GazeScreen& screen) {
    const QImage image = screen.grab().toImage();
    const QColor c = image.pixelColor(screen.targetRect("emergency").topLeft() + QPoint(20, 20));
    return c.red() > 180 && c.green() < 60 && c.blue() < 60;
  }

 private slots:
  void emergencyIconIsInTheTopLeftCorner() {
    GazeScreen screen;
    setUp(screen);
    const QRect r = screen.targetRect("emergency");
    QCOMPARE(r.topLeft(), QPoint(0, 0));
    QVERIFY(r.right() < screen.width() / 4);
    QVERIFY(r.bottom() < screen.height() / 4);
    QVERIFY(drawnRed(screen));
  }

  void dwellOnStartAsksAfterTheDwellNotBefore() {
    GazeScreen screen;
    setUp(screen);
    QSignalSpy start(&screen, &GazeScreen::startRequested);
    dwell(screen, "start", 0.9);
    QCOMPARE(screen.state(), SelectionState::Standby);
    dwell(screen, "start", 0.12);
    QCOMPARE(screen.state(), SelectionState::ConfirmingStart);
    QCOMPARE(start.count(), 0);  // a selection is only a question until confirmed

    dwell(screen, "confirm", 0.9);
    QCOMPARE(start.count(), 0);
    dwell(screen, "confirm", 0.12);
    QCOMPARE(start.count(), 1);
    QCOMPARE(screen.state(), SelectionState::Workspace);
  }

  void fullFlowEmitsTheChosenTargetAndTheAnswer() {
    GazeScreen screen;
    setUp(screen);
    QSignalSpy start(&screen, &GazeScreen::startRequested);
    QSignalSpy chosen(&screen, &GazeScreen::targetChosen);
    QSignalSpy answered(&screen, &GazeScreen::answered);
    QSignalSpy cancelled(&screen, &GazeScreen::selectionCancelled);
    dwell(screen, "start", 1.1);
    dwell(screen, "confirm", 1.1);
    QCOMPARE(start.count(), 1);
    dwell(screen, "alarm_button", 1.1);
    dwell(screen, "cancel", 1.1);
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(cancelled.at(0).at(0).toString(), QString("alarm_button"));
    dwell(screen, "cup", 1.1);
    QCOMPARE(screen.state(), SelectionState::ConfirmingTarget);
    dwell(screen, "confirm", 1.1);
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen.at(0).at(0).toString(), QString("cup"));
    QCOMPARE(screen.state(), SelectionState::Busy);

    screen.askGoStop(tr("Drink finished?"));
    dwell(screen, "go", 1.1);
    QCOMPARE(answered.count(), 1);
    QCOMPARE(answered.at(0).at(0).toBool(), true);
  }

  void emergencyIsDrawnAndSelectableInEveryState() {
    for (int state = 0; state <= static_cast<int>(SelectionState::EmergencyStopped); ++state) {
      GazeScreen screen;
      setUp(screen);
      switch (static_cast<SelectionState>(state)) {
        case SelectionState::Standby:
          break;
        case SelectionState::ConfirmingStart:
          dwell(screen, "start", 1.1);
          break;
        case SelectionState::Workspace:
          screen.showWorkspace();
          break;
        case SelectionState::ConfirmingTarget:
          screen.showWorkspace();
          dwell(screen, "rest", 1.1);
          break;
        case SelectionState::Busy:
          screen.showBusy();
          break;
        case SelectionState::Question:
          screen.askGoStop(tr("Continue?"));
          break;
        case SelectionState::EmergencyStopped:
          screen.showEmergencyStopped();
          break;
      }
      QCOMPARE(static_cast<int>(screen.state()), state);
      QVERIFY2(drawnRed(screen), reachstim::gaze::name(screen.state()));
      QSignalSpy stop(&screen, &GazeScreen::emergencyStopRequested);
      dwell(screen, "emergency", 0.3);
      QCOMPARE(stop.count(), 0);
      dwell(screen, "emergency", 0.14);  // the short emergency dwell, no confirmation step
      QVERIFY2(stop.count() == 1, reachstim::gaze::name(static_cast<SelectionState>(state)));
      QCOMPARE(screen.state(), SelectionState::EmergencyStopped);
    }
  }

  void clickOnTheEmergencyIconStopsAtOnce() {
    GazeScreen screen;
    setUp(screen);
    screen.askGoStop(tr("Continue?"));
    QSignalSpy stop(&screen, &GazeScreen::emergencyStopRequested);
    QTest::mouseClick(&screen, Qt::LeftButton, Qt::NoModifier, screen.targetRect("emergency").center());
    QCOMPARE(stop.count(), 1);
    QCOMPARE(screen.state(), SelectionState::EmergencyStopped);
  }

  void aTrackerBackendFeedsTheSameSelection() {
    GazeScreen screen;
    setUp(screen);
    screen.setPointerAsGaze(false);
    const reachstim::gaze::Rect start = reachstim::gaze::kStartRect;
    const QPointF centre(start.x + start.w / 2, start.y + start.h / 2);
    for (int i = 0; i <= 50; ++i) {
      screen.feedGaze(i * 0.02, centre, true);
    }
    QCOMPARE(screen.state(), SelectionState::ConfirmingStart);
  }

  void pointerOutsideTheScreenIsNoGaze() {
    GazeScreen screen;
    setUp(screen);
    dwell(screen, "start", 0.8);
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(&screen, &leave);
    for (int i = 0; i < 20; ++i) {  // 0.4 s away: longer than a blink
      now_ += 0.02;
      screen.pollPointer();
    }
    dwell(screen, "start", 0.8);  // 0.8 s since coming back: not yet
    QCOMPARE(screen.state(), SelectionState::Standby);
    dwell(screen, "start", 0.3);
    QCOMPARE(screen.state(), SelectionState::ConfirmingStart);
  }
};

QTEST_MAIN(TstGazeScreen)
#include "tst_gaze_screen.moc"
