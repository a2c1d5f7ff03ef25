// `reachstim-cli emulate` and `trial` on hardware, the short cases: the emulator's links and its exit on
// SIGTERM, the device's answers on its pseudo-terminal, the trial's refusals of bad input, and the
// emulator killed in the middle of a trial (the safe state in the files, one line naming the device).
#include "tests/app/cli_emulate/emulator_process.h"

#include "devices/sciencemode1/sm1_protocol.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

using namespace reachstim::testing;

namespace {

// Writes `bytes` to the device at `path` and returns what it answers within `timeout_ms`.
QByteArray exchange(int fd, const QByteArray& bytes, int expected, int timeout_ms = 2000) {
  if (::write(fd, bytes.constData(), static_cast<size_t>(bytes.size())) != bytes.size()) {
    return {};
  }
  QByteArray answer;
  QElapsedTimer timer;
  timer.start();
  while (answer.size() < expected && timer.elapsed() < timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) > 0) {
      char buffer[64];
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0) {
        answer.append(buffer, static_cast<int>(n));
      }
    }
  }
  return answer;
}

}  // namespace

class TestCliEmulate : public QObject {
  Q_OBJECT

 private slots:
  void writesTheLinksAndExitsOnSigterm() {
    QTemporaryDir dir;
    const QString links = dir.filePath("links/nested");  // created by the emulator
    auto emulator = startEmulator(links);
    const QString stimulator = readLine(QDir(links).filePath("rehastim1"));
    const QString board = readLine(QDir(links).filePath("exoboard"));
    QVERIFY2(!stimulator.isEmpty() && !board.isEmpty(), emulator->readAllStandardError().constData());
    QVERIFY(stimulator != board);
    for (const QString& path : {stimulator, board}) {
      QVERIFY2(QFileInfo(path).exists() && path.startsWith("/dev/pts/"), qPrintable(path));
    }
    // The device answers as the RehaStim 1 does (docs/SCIENCEMODE.md 5.8): init accepted, an update with a
    // wrong checksum refused, a continuation byte alone not answered at all, stop accepted.
    const int fd = ::open(stimulator.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    QVERIFY(fd >= 0);
    termios raw{};
    ::tcgetattr(fd, &raw);
    cfmakeraw(&raw);
    ::tcsetattr(fd, TCSANOW, &raw);
    QCOMPARE(exchange(fd, QByteArray::fromHex("98036001104E"), 1), QByteArray::fromHex("01"));
    QCOMPARE(exchange(fd, QByteArray::fromHex("B1014814014814014814014814"), 1), QByteArray::fromHex("40"));
    QCOMPARE(exchange(fd, QByteArray::fromHex("13"), 1, 300), QByteArray());
    QCOMPARE(exchange(fd, QByteArray::fromHex("C0"), 1), QByteArray::fromHex("81"));
    ::close(fd);

    ::kill(static_cast<pid_t>(emulator->processId()), SIGTERM);
    QVERIFY(emulator->waitForFinished(30000));
    QCOMPARE(emulator->exitStatus(), QProcess::NormalExit);
    QCOMPARE(emulator->exitCode(), 0);
    const QString err = QString::fromUtf8(emulator->readAllStandardError());
    QVERIFY2(err.contains("ready: rehastim1 " + stimulator + ", exoboard " + board), qPrintable(err));
    QVERIFY2(err.contains("SM1 3 commands (1 refused)"), qPrintable(err));
    // The contract's files stay after the exit.
    QCOMPARE(readLine(QDir(links).filePath("rehastim1")), stimulator);
    QCOMPARE(readLine(QDir(links).filePath("exoboard")), board);
  }

  void badInputIsRefused() {
    QTemporaryDir dir;
    QCOMPARE(runCli({"emulate"}).exitCode, 2);  // --links is required
    QCOMPARE(runCli({"emulate", "--links", dir.path(), "--subject", "S9"}).exitCode, 2);
    // With hardware the trial starts from a calibration, needs both devices and knows the cup.
    const CliRun noCalibration = runCli({"trial", "--stimulator", "rehastim1:/dev/null", "--exoskeleton",
                                         "exoboard:/dev/null", "--out", dir.filePath("out")});
    QCOMPARE(noCalibration.exitCode, 2);
    QVERIFY2(noCalibration.err.contains("--calibration"), noCalibration.err.constData());
    const CliRun oneDevice =
        runCli({"trial", "--stimulator", "rehastim1:/dev/null", "--out", dir.filePath("out")});
    QCOMPARE(oneDevice.exitCode, 2);
    QVERIFY2(oneDevice.err.contains("--exoskeleton"), oneDevice.err.constData());
    const CliRun badObject = runCli({"trial", "--object", "cup=1,2", "--out", dir.filePath("out")});
    QCOMPARE(badObject.exitCode, 2);
    QVERIFY2(badObject.err.contains("--object"), badObject.err.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath("out")));
  }

  void killedEmulatorEndsTheTrialInTheSafeState() {
    QTemporaryDir dir;
    const CliRun vp = runCli({"trial", "--subject", "S1", "--out", dir.filePath("vp")}, 300000);
    QCOMPARE(vp.exitCode, 0);
    const QString links = dir.filePath("links");
    auto emulator = startEmulator(links);
    QVERIFY(!readLine(QDir(links).filePath("exoboard")).isEmpty());
    QProcess trial;
    trial.setProcessEnvironment(englishEnvironment());
    trial.start(REACHSTIM_BINARY_DIR "/reachstim-cli",
                {"trial", "--stimulator", "rehastim1:" + readLine(QDir(links).filePath("rehastim1")),
                 "--exoskeleton", "exoboard:" + readLine(QDir(links).filePath("exoboard")), "--calibration",
                 dir.filePath("vp/calibration.json"), "--task", "drinking", "--object",
                 "cup=" + cupOf(dir.filePath("vp")), "--out", dir.filePath("hw")});
    // Let the first movement start (the START answer comes after 1 s), then pull the plug on both devices.
    QTest::qWait(6000);
    QVERIFY2(trial.state() == QProcess::Running, trial.readAllStandardError().constData());
    ::kill(static_cast<pid_t>(emulator->processId()), SIGKILL);
    QVERIFY(emulator->waitForFinished(10000));
    QVERIFY(trial.waitForFinished(60000));
    const QString err = QString::fromUtf8(trial.readAllStandardError());
    QCOMPARE(trial.exitStatus(), QProcess::NormalExit);
    QVERIFY2(trial.exitCode() != 0, qPrintable(err));
    // One line of the command's own, naming the device and what happened.
    QStringList own;
    for (const QString& line : err.split('\n')) {
      if (line.startsWith("reachstim-cli trial:")) {
        own << line;
      }
    }
    QCOMPARE(own.size(), 1);
    QVERIFY2(own[0].contains(QRegularExpression("(stimulator RehaStim 1|exoskeleton exoskeleton board) on "
                                                "/dev/pts/\\d+: disconnected")),
             qPrintable(own[0]));
    QVERIFY2(own[0].contains("safe state"), qPrintable(own[0]));
    // The files are complete, with the headers of the virtual-patient trial; the last row is the safe
    // state: no charge on any channel, every brake locked.
    for (const char* name : {"movements.csv", "timeseries.csv", "events.csv"}) {
      const QList<QStringList> rows = csvRows(dir.filePath(QString("hw/") + name));
      QVERIFY2(!rows.isEmpty(), name);
      QCOMPARE(rows.first(), csvRows(dir.filePath(QString("vp/") + name)).first());
    }
    const QList<QStringList> series = csvRows(dir.filePath("hw/timeseries.csv"));
    QVERIFY(series.size() > 100);  // several seconds at 25 Hz
    const QStringList header = series.first();
    const QStringList last = series.last();
    QCOMPARE(last.size(), header.size());
    for (const char* charge : {"q_biceps", "q_deltoid_ant", "q_deltoid_med", "q_deltoid_post"}) {
      QCOMPARE(last.value(static_cast<int>(header.indexOf(charge))).toDouble(), 0.0);
    }
    for (const char* brake : {"brake_theta_u", "brake_phi_u", "brake_theta_f"}) {
      QCOMPARE(last.value(static_cast<int>(header.indexOf(brake))), QString("1"));
    }
    const QList<QStringList> events = csvRows(dir.filePath("hw/events.csv"));
    bool fault = false;
    for (const QStringList& row : events) {
      fault = fault || row.value(3) == "safety_fault";
    }
    QVERIFY(fault);
  }
};

QTEST_GUILESS_MAIN(TestCliEmulate)
#include "tst_cli_emulate.moc"
