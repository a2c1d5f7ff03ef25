// Every reachstim-cli command's options as another program sees them: "COMMAND --help" lists them on
// stdout (exit 0), an unknown option is refused with one line on stderr and exit code 2, and a value
// that starts with '-' (a negative number) is a value, not an option.
#include <QJsonArray>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/support/cli_process.h"

#include <cmath>

using reachstim::testing::CliRun;
using reachstim::testing::runCli;

namespace {

// Each command with the options its --help must list: the contract of README.md's reachstim-cli table.
const QList<QPair<QString, QStringList>> kCommandOptions = {
    {"identify", {"--step", "--delay"}},
    {"design", {"--b0", "--a1", "--a2", "--tr1", "--d1", "--tr2", "--d2", "--delay"}},
    {"fk", {"--params", "--angles"}},
    {"ik", {"--params", "--target"}},
    {"calibrate", {"--poses"}},
    {"trial",
     {"--subject",
      "--task",
      "--repeat",
      "--seed",
      "--no-slip-correction",
      "--controller",
      "--no-learning",
      "--rest",
      "--fatigue-factor",
      "--reidentify",
      "--realtime",
      "--calibration",
      "--db",
      "--patient",
      "--date",
      "--stimulator",
      "--exoskeleton",
      "--tracker",
      "--object",
      "--fault",
      "--link",
      "--link-key",
      "--out",
      "--no-tracker-correction",
      "--calibration-poses"}},
    {"emulate", {"--subject", "--seed", "--links"}},
    {"track", {"--replay", "--out"}},
    {"stim", {"--device", "--channel", "--charge", "--seconds", "--ack-timeout-ms"}},
    {"study",
     {"--no-slip-correction", "--no-tracker-correction", "--calibration-poses", "--controller",
      "--no-learning", "--repeat", "--seed", "--task", "--cohort", "--count", "--out"}},
    {"export", {"--db", "--trial", "--session", "--out"}},
    {"db", {"check", "--db"}},
    {"report", {"--db", "--session", "--out"}},
    {"progress", {"--db", "--patient", "--out"}},
    {"soak", {"--trials", "--seed", "--keep-timeseries", "--out"}},
};

void expectBadInput(const CliRun& run, const char* mentions) {
  QCOMPARE(run.exitCode, 2);
  QVERIFY2(run.out.isEmpty(), run.out.constData());
  QVERIFY2(run.err.endsWith('\n') && run.err.count('\n') == 1, run.err.constData());
  QVERIFY2(run.err.contains(mentions), run.err.constData());
}

}  // namespace

class TstCliOptions : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  QString simpleParams() {
    const QString path = dir_.filePath("simple.json");
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(R"({"l_u": 0.3, "l_f": 0.35, "phi_f": 0, "euler": [0, 0, 0], "t_k": [0, 0, 0]})");
    return path;
  }

 private slots:
  void helpListsEachCommandsOptions_data() {
    QTest::addColumn<QString>("command");
    QTest::addColumn<QStringList>("options");
    for (const auto& [command, options] : kCommandOptions) {
      QTest::newRow(qPrintable(command)) << command << options;
    }
  }
  void helpListsEachCommandsOptions() {
    QFETCH(QString, command);
    QFETCH(QStringList, options);
    for (const QString& help : {QString("--help"), QString("-h")}) {
      const CliRun run = runCli({command, help});
      QVERIFY2(run.exitCode == 0, run.err.constData());
      QVERIFY2(run.err.isEmpty(), run.err.constData());
      const QStringList lines = QString::fromUtf8(run.out).split('\n');
      QVERIFY2(lines.first().startsWith("usage: reachstim-cli " + command + " "), run.out.constData());
      for (const QString& option : options + QStringList{"--help"}) {
        // Listed on a line of its own, followed by a description.
        const QStringList listed = lines.filter(
            QRegularExpression("^  (-h, )?" + QRegularExpression::escape(option) + "( \\S+)?  +\\S"));
        QVERIFY2(listed.size() == 1, qPrintable(command + ": " + option + " in\n" + run.out));
      }
      // Nothing else is listed: the options the command takes are exactly these.
      QCOMPARE(lines.filter(QRegularExpression("^  --")).size(),
               options.filter(QRegularExpression("^--")).size());
    }
  }
  void helpStillListsTheCommands() {
    const CliRun run = runCli({"help"});
    QCOMPARE(run.exitCode, 0);
    for (const auto& [command, options] : kCommandOptions) {
      QVERIFY2(run.out.contains("\n  " + command.toUtf8() + " "), qPrintable(command));
    }
  }
  void everyCommandRefusesAnUnknownOption() {
    for (const auto& [command, options] : kCommandOptions) {
      const QStringList args =
          command == "db" ? QStringList{"db", "check", "--bogus", "1"} : QStringList{command, "--bogus", "1"};
      expectBadInput(runCli(args), "--bogus");
    }
    // Options are spelled with "--" only.
    expectBadInput(runCli({"fk", "-params", simpleParams(), "--angles", "0,0,0"}), "-params");
  }
  void valuesStartingWithADashAreValues() {
    // Straight arm (theta_f = 0) swung back by theta_u = -0.2 rad: hand = -(l_u + l_f) (sin 0.2, 0, cos 0.2)
    // with the arm pointing down; a "-0.2" read as anything else moves it elsewhere.
    const CliRun fk = runCli({"fk", "--params", simpleParams(), "--angles", "-0.2,0,0"});
    QVERIFY2(fk.exitCode == 0, fk.err.constData());
    const QJsonArray p = fk.json()["position"].toArray();
    QCOMPARE(p.size(), 3);
    QVERIFY(std::abs(p[0].toDouble() + 0.65 * std::sin(0.2)) < 1e-12);
    QVERIFY(std::abs(p[1].toDouble()) < 1e-12);
    QVERIFY(std::abs(p[2].toDouble() + 0.65 * std::cos(0.2)) < 1e-12);
    // The target is read and judged (1 m from the shoulder), not taken for an option.
    expectBadInput(runCli({"ik", "--params", simpleParams(), "--target", "-1,0,0"}), "(1.000 m");
    expectBadInput(runCli({"trial", "--seed", "-1", "--out", dir_.filePath("t")}),
                   "--seed must be a non-negative");
    // "--a1 -1.8": the paper's plant has a negative a1.
    const CliRun design = runCli({"design", "--b0", "0.004", "--a1", "-1.8", "--a2", "0.8125"});
    QVERIFY2(design.exitCode == 0, design.err.constData());
    QCOMPARE(design.json()["S"].toArray().size(), 7);
  }
  void missingValuesAndStrayArgumentsAreRefused() {
    expectBadInput(runCli({"fk", "--params", simpleParams(), "--angles"}), "option --angles needs a value");
    expectBadInput(runCli({"fk", "--params", simpleParams(), "--angles", "0,0,0", "stray"}),
                   "unexpected argument 'stray'");
    expectBadInput(runCli({"db", "check", "--db", simpleParams(), "more"}), "unexpected argument 'more'");
    expectBadInput(runCli({"db", "--db", simpleParams()}), "usage: db check --db FILE");
  }
};

QTEST_GUILESS_MAIN(TstCliOptions)
#include "tst_cli_options.moc"
