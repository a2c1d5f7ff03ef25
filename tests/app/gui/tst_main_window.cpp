// The main window opens and always shows the emergency stop, reachable by click and by key.
#include "app/gui/main_window.h"
#include "widgets/indicators/emergency_stop_button.h"

#include <QSignalSpy>
#include <QStatusBar>
#include <QtTest>

class TstMainWindow : public QObject {
  Q_OBJECT
 private slots:
  void opensWithEmergencyStop() {
    reachstim::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* stop = window.findChild<reachstim::EmergencyStopButton*>("emergencyStop");
    QVERIFY(stop);
    QVERIFY(stop->isVisible());
    QSignalSpy spy(stop, &reachstim::EmergencyStopButton::emergencyStopRequested);
    QTest::mouseClick(stop, Qt::LeftButton);
    QCOMPARE(spy.count(), 1);
    QVERIFY(window.statusBar()->currentMessage().contains("Emergency stop"));
  }
  void escapeKeyTriggersEmergencyStop() {
    reachstim::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.statusBar()->currentMessage().isEmpty());
    QTest::keyClick(&window, Qt::Key_Escape);
    QVERIFY(window.statusBar()->currentMessage().contains("Emergency stop"));
  }
};

QTEST_MAIN(TstMainWindow)
#include "tst_main_window.moc"
