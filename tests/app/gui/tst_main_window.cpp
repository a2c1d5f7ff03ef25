// The main window: the emergency stop is always visible, and its button, Space and Esc stop stimulation
// within one tick -- every telemetry record from the tick after the press on has zero charge and all brakes
// locked -- while a muscle is being stimulated, also with the focus on a wizard button. Geometry is restored
// from the settings. Long header texts (a database path, the safe-state message) are elided and never
// widen the window. The live plots' axis labels fit beside their plots in every language.
#include "app/gui/bedside_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/recording_panel.h"
#include "app/gui/setup_controller.h"
#include "app/gui/setup_tab.h"
#include "app/gui/setup_wizard.h"
#include "app/i18n/language.h"
#include "tests/support/simulated_bedside.h"
#include "widgets/gaze/gaze_screen.h"
#include "widgets/indicators/elided_label.h"
#include "widgets/indicators/emergency_stop_button.h"
#include "widgets/plots/monitor_view.h"
#include "widgets/wizard/threshold_page.h"

#include <qcustomplot.h>

#include <QDir>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using reachstim::gui::MainWindow;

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
  // A rotated axis label longer than its plot's height is cut at the top (German "Bremsen (oben = fest)"
  // was): each label's text must fit in its axis rect at the window's default size.
  void plotAxisLabelsFitInEveryLanguage_data() {
    QTest::addColumn<QString>("language");
    for (const char* language : {"en", "de", "it"}) {
      QTest::newRow(language) << QString(language);
    }
  }
  void plotAxisLabelsFitInEveryLanguage() {
    QFETCH(QString, language);
    i18n::Translators translators;
    QVERIFY(translators.install(language));
    auto s = settings("labels-" + language + ".ini");
    MainWindow window(*s, options(settings::RunMode::Fast),
                      support::simulatedFor(options(settings::RunMode::Fast)));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCustomPlot* plot = window.monitor()->plot();
    for (QWidget* w = plot; w && w != &window; w = w->parentWidget()) {
      if (auto* tabs =
              qobject_cast<QTabWidget*>(w->parentWidget() ? w->parentWidget()->parentWidget() : nullptr)) {
        tabs->setCurrentWidget(w);  // the tab that holds the live plots
      }
    }
    QTRY_VERIFY(plot->isVisible());
    plot->replot();
    int checked = 0;
    for (QCPAxisRect* rect : plot->axisRects()) {
      const QCPAxis* axis = rect->axis(QCPAxis::atLeft);
      if (axis->label().isEmpty()) {
        continue;
      }
      const QRect text = QFontMetrics(axis->labelFont()).boundingRect(QRect(), 0, axis->label());
      QVERIFY2(text.width() <= rect->height(),
               qPrintable(QString("'%1' is %2 px long beside a plot %3 px high")
                              .arg(axis->label())
                              .arg(text.width())
                              .arg(rect->height())));
      ++checked;
    }
    QCOMPARE(checked, 3);  // angles, charges, brakes
  }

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

  // The header's texts follow the patient and the machine, not the window: a database in a deep folder
  // and the emergency stop's safe-state message are elided, the window keeps the size it was given, the
  // stop button stays in place, and the tooltips hold the full texts. Long in any checkout: the path is made
  // long here, whatever the temporary folder's own length.
  void longHeaderTextsNeverWidenTheWindow() {
    auto s = settings("long.ini");
    gui::BedsideOptions o = options(settings::RunMode::Fast);
    const QString folder = QString(200, 'd');  // not there: the header says which file was not opened
    o.database = QDir(dir_.filePath(folder)).filePath("reachstim.sqlite");
    MainWindow window(*s, o, support::simulatedFor(o));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    gui::SetupWizard* wizard = window.setupTab()->wizard();  // an activity runs, so the stop latches
    QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
    auto* start = wizard->thresholdPage()->findChild<QPushButton*>("startButton");
    QVERIFY(QTest::qWaitFor([&] { return start->isEnabled(); }, 10000));  // the page is up and running
    QCoreApplication::sendPostedEvents();
    const QSize given(1234, 789);
    window.resize(given);
    QTRY_COMPARE(window.size(), given);
    const int minimumBefore = window.minimumSizeHint().width();
    const QWidget* header = window.recordingPanel()->parentWidget();  // patient, devices, recording, stop
    const int headerBefore = header->minimumSizeHint().width();
    auto* stop = window.findChild<EmergencyStopButton*>("emergencyStop");
    const QRect stopBefore = stop->geometry();
    QVERIFY2(minimumBefore <= given.width(), qPrintable(QString::number(minimumBefore)));

    auto* database = qobject_cast<ElidedLabel*>(window.recordingPanel()->databaseLabel());
    QVERIFY(database);
    QVERIFY2(database->text().contains(folder), qPrintable(database->text()));
    QCOMPARE(database->toolTip(), database->text());
    QVERIFY2(database->shownText().contains(QChar(0x2026)), qPrintable(database->shownText()));

    QTest::keyClick(&window, Qt::Key_Space);
    auto* safety = window.findChild<ElidedLabel*>("safetyState");
    QVERIFY(safety);
    QTRY_VERIFY_WITH_TIMEOUT(safety->toolTip().contains("SAFE STATE"), 10000);
    QVERIFY2(safety->toolTip().contains("emergency stop from keyboard"), qPrintable(safety->toolTip()));
    QCoreApplication::sendPostedEvents();  // the layout requests the longer text posted
    QCoreApplication::processEvents();

    QCOMPARE(window.size(), given);
    QVERIFY2(window.minimumSizeHint().width() <= minimumBefore,
             qPrintable(QString("%1 > %2").arg(window.minimumSizeHint().width()).arg(minimumBefore)));
    QVERIFY2(header->minimumSizeHint().width() <= headerBefore,
             qPrintable(QString("%1 > %2").arg(header->minimumSizeHint().width()).arg(headerBefore)));
    QCOMPARE(stop->geometry(), stopBefore);  // the stop stays where the therapist's hand is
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
