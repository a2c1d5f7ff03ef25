// A whole drinking trial through the real protocols: `reachstim-cli trial --stimulator rehastim1:...
// --exoskeleton exoboard:...` against `reachstim-cli emulate`, from the calibration of a virtual-patient
// trial of the same subject and seed. It must complete and reach every target within the tolerance the
// virtual-patient trial meets; both trials' per-movement distances are printed. About a minute of wall
// clock (the trial runs at 25 Hz).
#include "tests/app/cli_emulate/emulator_process.h"

#include <QTemporaryDir>
#include <QTest>

#include <signal.h>

using namespace reachstim::testing;

namespace {

// Every movement of both trials ends within this distance of its target (exoskeleton FK, m), and the
// mean over the trial's movements within kMeanTolerance_m. The virtual-patient trial (virtual clock)
// stays within 1-4 cm per movement (S1, seed 1); the wall-clock run through the protocols repeats it
// with real timing and jitter, more brake slips and a spread from run to run: measured 0.5-5.4 cm per
// movement and a mean of 1.9 cm (README). The bounds are of the paper's order (Table 3: 7.6 cm at the
// object via the exoskeleton, 1.5 cm over all positions).
constexpr double kTolerance_m = 0.08;
constexpr double kMeanTolerance_m = 0.03;

struct Movement {
  QString name;
  double error_m = 0.0;
  bool trackerEmpty = true;
};

QList<Movement> movementsOf(const QString& dir) {
  const QList<QStringList> rows = csvRows(QDir(dir).filePath("movements.csv"));
  QList<Movement> movements;
  if (rows.isEmpty()) {
    return movements;
  }
  const QStringList header = rows.first();
  for (qsizetype i = 1; i < rows.size(); ++i) {
    Movement m;
    m.name = rows[i].value(header.indexOf("movement"));
    m.error_m = rows[i].value(header.indexOf("error_exo_m")).toDouble();
    m.trackerEmpty = rows[i].value(header.indexOf("tracker_x")).isEmpty() &&
                     rows[i].value(header.indexOf("error_tracker_m")).isEmpty();
    movements << m;
  }
  return movements;
}

}  // namespace

class TestCliEmulateTrial : public QObject {
  Q_OBJECT

 private slots:
  void drinkingTrialReachesItsTargetsThroughTheProtocols() {
    QTemporaryDir dir;
    const CliRun vp =
        runCli({"trial", "--subject", "S1", "--seed", "1", "--out", dir.filePath("vp")}, 300000);
    QCOMPARE(vp.exitCode, 0);
    const QString links = dir.filePath("links");
    auto emulator = startEmulator(links);
    QVERIFY2(!readLine(QDir(links).filePath("exoboard")).isEmpty(),
             emulator->readAllStandardError().constData());
    const CliRun hw =
        runCli({"trial", "--stimulator", "rehastim1:" + readLine(QDir(links).filePath("rehastim1")),
                "--exoskeleton", "exoboard:" + readLine(QDir(links).filePath("exoboard")), "--calibration",
                dir.filePath("vp/calibration.json"), "--task", "drinking", "--object",
                "cup=" + cupOf(dir.filePath("vp")), "--out", dir.filePath("hw")},
               300000);
    ::kill(static_cast<pid_t>(emulator->processId()), SIGTERM);
    QVERIFY(emulator->waitForFinished(30000));
    qInfo("emulator: %s", emulator->readAllStandardError().trimmed().constData());
    QVERIFY2(hw.exitCode == 0, hw.err.constData());
    QCOMPARE(hw.json()["completed"].toInt(), 1);

    const QList<Movement> simulated = movementsOf(dir.filePath("vp"));
    const QList<Movement> emulated = movementsOf(dir.filePath("hw"));
    QCOMPARE(emulated.size(), simulated.size());
    double meanSimulated = 0.0;
    double meanEmulated = 0.0;
    for (qsizetype i = 0; i < emulated.size(); ++i) {
      qInfo("%-13s virtual patient %.2f cm, through the protocols %.2f cm", qPrintable(emulated[i].name),
            simulated[i].error_m * 100, emulated[i].error_m * 100);
      QCOMPARE(emulated[i].name, simulated[i].name);
      QVERIFY(simulated[i].error_m < kTolerance_m);
      QVERIFY2(emulated[i].error_m < kTolerance_m, qPrintable(emulated[i].name));
      meanSimulated += simulated[i].error_m / static_cast<double>(simulated.size());
      meanEmulated += emulated[i].error_m / static_cast<double>(emulated.size());
      // No camera on hardware: the tracker cells are empty, not zero; the virtual patient's are filled.
      QVERIFY(emulated[i].trackerEmpty);
      QVERIFY(!simulated[i].trackerEmpty);
    }
    qInfo("mean          virtual patient %.2f cm, through the protocols %.2f cm", meanSimulated * 100,
          meanEmulated * 100);
    QVERIFY(meanSimulated < kMeanTolerance_m);
    QVERIFY(meanEmulated < kMeanTolerance_m);
  }
};

QTEST_GUILESS_MAIN(TestCliEmulateTrial)
#include "tst_cli_emulate_trial.moc"
