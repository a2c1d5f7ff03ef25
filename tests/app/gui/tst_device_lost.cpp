// The main window on real device backends: a RehaStim 1 (the fake device of tests/devices/sciencemode1)
// and the exoskeleton board (the board side of devices/exo_board) on pseudo-terminals, built by the
// application's factory from `rehastim1:PORT` and `exoboard:PORT`. The header names each device with its
// port and shows it connected; pulling one (the pty's master closed, as a pulled USB cable) shows that
// device lost with the reason, the safe state latched, and a status-bar message naming the device. The
// set-up wizard offers the brake release instead of the simulated hands. A pty has no parity and no modem
// lines, so nothing here covers those.
#include "app/backends/backend_factory.h"
#include "app/gui/device_status.h"
#include "app/gui/main_window.h"
#include "app/gui/setup_controller.h"
#include "devices/exo_board/exoboard_board.h"
#include "tests/devices/sciencemode1/fake_rehastim1.h"
#include "tests/support/board_on_pty.h"
#include "tests/support/cli_process.h"

#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace reachstim;
using reachstim::gui::DeviceHealth;
using reachstim::gui::Health;

namespace {

class StillArm : public exoboard::BoardHardware {
 public:
  exoboard::EncoderReading readEncoders() override { return {{0.3, 0.1, 0.8}, {}}; }
  void driveBrakes(const BrakeArray&) override {}
};

}  // namespace

class TstDeviceLost : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  struct Bedside {
    sciencemode1::testing::FakeRehastim1 stimulator;
    StillArm arm;
    support::BoardOnPty board{arm};
    std::unique_ptr<settings::AppSettings> settings;
    std::unique_ptr<gui::MainWindow> window;
  };

  // Both devices up, the window holding the arm at 25 Hz, the header showing both connected.
  void open(Bedside& b, const QString& name) {
    QVERIFY2(
        b.stimulator.ok() && b.board.ok(),
        "no pseudo-terminal available (openpty failed): these tests are the proof of the GUI on devices");
    backends::BackendOptions devices;
    devices.stimulator = "rehastim1:" + b.stimulator.path();
    devices.exoskeleton = "exoboard:" + b.board.path();
    auto made = backends::makeBackends(devices);
    QVERIFY2(made, made ? "" : made.error().c_str());
    b.settings = std::make_unique<settings::AppSettings>(
        std::make_unique<QSettings>(dir_.filePath(name + ".ini"), QSettings::IniFormat));
    b.settings->setExportDirectory(dir_.filePath("out"));
    gui::BedsideOptions options;
    options.database = dir_.filePath(name + ".sqlite");
    b.window = std::make_unique<gui::MainWindow>(*b.settings, options, std::move(made.value()));
    b.window->show();
    b.window->setupSession().hold();
    const auto& health = [&] { return b.window->devicePanel()->health(); };
    QTRY_VERIFY_WITH_TIMEOUT(health().state[DeviceHealth::Stimulator] == Health::Ok &&
                                 health().state[DeviceHealth::Exoskeleton] == Health::Ok,
                             10000);
    QCOMPARE(health().source[DeviceHealth::Stimulator],
             QString("RehaStim 1 (%1)").arg(QString::fromStdString(b.stimulator.path())));
    QCOMPARE(health().source[DeviceHealth::Exoskeleton],
             QString("exoskeleton board (%1)").arg(QString::fromStdString(b.board.path())));
    QVERIFY(!health().latched);
  }

  static void expectLost(Bedside& b, DeviceHealth::Device device, const char* name) {
    const auto& health = [&] { return b.window->devicePanel()->health(); };
    QTRY_VERIFY_WITH_TIMEOUT(health().state[device] == Health::Lost && health().latched, 10000);
    QVERIFY2(health().why[device].contains("disconnected"), qPrintable(health().why[device]));
    const QString safety = b.window->devicePanel()->safetyText();
    qInfo("header: %s", qPrintable(safety));
    QVERIFY2(safety.contains(QString("%1 lost").arg(name)) && safety.contains("SAFE STATE"),
             qPrintable(safety));
    QVERIFY2(b.window->statusBar()->currentMessage().contains(QString("%1 lost").arg(name)),
             qPrintable(b.window->statusBar()->currentMessage()));
    // The hold activity goes on in the safe state: nothing stimulated, every brake commanded locked.
    const auto& log = b.window->controller().current()->log();
    QVERIFY(log.hasStatus && log.status.latched);
    QCOMPARE(log.status.charge_uC, MuscleArray{});
    QVERIFY(log.status.brakes_locked[0] && log.status.brakes_locked[1] && log.status.brakes_locked[2]);
  }

 private slots:
  // A device that cannot be opened ends the program before any window opens, with the reason (main.cpp).
  void aDeviceThatCannotBeOpenedEndsTheProgram() {
    QProcessEnvironment env = testing::englishEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.filePath("config"));  // no stored device specs of the user
    env.insert("XDG_DATA_HOME", dir_.filePath("data"));
    const QString gui = QString(REACHSTIM_BINARY_DIR) + "/reachstim";
    const auto missing =
        testing::runProgram(gui, {"--exoskeleton", "exoboard:/dev/no-such-exoboard"}, 60000, env);
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains("The devices could not be opened") &&
                 missing.err.contains("/dev/no-such-exoboard"),
             missing.err.constData());
    const auto unknown = testing::runProgram(gui, {"--exoskeleton", "exo:/dev/ttyACM0"}, 60000, env);
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("unknown exoskeleton 'exo:/dev/ttyACM0'"), unknown.err.constData());
    const auto stimulator =
        testing::runProgram(gui, {"--stimulator", "rehastim1:/dev/no-such-rehastim"}, 60000, env);
    QCOMPARE(stimulator.exitCode, 2);
    QVERIFY2(stimulator.err.contains("/dev/no-such-rehastim"), stimulator.err.constData());
  }

  void theExoskeletonPulledIsShownLost() {
    Bedside b;
    open(b, "exo");
    if (QTest::currentTestFailed()) {
      return;
    }
    // Real devices: the therapist's own hands place the arm.
    QVERIFY(!b.window->setupSession().simulatedHands());
    b.board.pull();
    expectLost(b, DeviceHealth::Exoskeleton, "Exoskeleton");
    QCOMPARE(b.window->devicePanel()->health().state[DeviceHealth::Stimulator], Health::Ok);
  }

  void theStimulatorPulledIsShownLost() {
    Bedside b;
    open(b, "stim");
    if (QTest::currentTestFailed()) {
      return;
    }
    b.stimulator.vanish();
    expectLost(b, DeviceHealth::Stimulator, "Stimulator");
  }
};

QTEST_MAIN(TstDeviceLost)
#include "tst_device_lost.moc"
