// The option parser every reachstim-cli command shares.
#include "app/cli/cli_args.h"

#include <QtTest>

using reachstim::cli::CliArgs;

class TstCliArgs : public QObject {
  Q_OBJECT
 private slots:
  void parsesValuesAndFlags() {
    auto args =
        CliArgs::parse({"--subject", "S1", "--no-slip-correction", "--repeat", "5"}, {"no-slip-correction"});
    QVERIFY(args.ok());
    QCOMPARE(args->value("subject"), QString("S1"));
    QVERIFY(args->has("no-slip-correction"));
    QCOMPARE(args->number("repeat", 1).value(), 5.0);
    QCOMPARE(args->number("seed", 7).value(), 7.0);
  }
  void rejectsMissingValueAndStrayArgument() {
    QVERIFY(!CliArgs::parse({"--out"}).ok());
    QVERIFY(CliArgs::parse({"stray"}).error().find("stray") != std::string::npos);
  }
  void parsesTriples() {
    auto args = CliArgs::parse({"--angles", "0.1, -0.2,3e-1"});
    auto v = args->triple("angles");
    QVERIFY(v.ok());
    QCOMPARE(v.value()[1], -0.2);
    QVERIFY(!reachstim::cli::parseTriple("1,2").ok());
    QVERIFY(!reachstim::cli::parseTriple("1,x,2").ok());
    QVERIFY(!reachstim::cli::parseTriple("1,nan,2").ok());
    QVERIFY(!args->triple("target").ok());
  }
  void reportsUnknownOptionsAndBadNumbers() {
    auto args = CliArgs::parse({"--b0", "abc", "--typo", "1"});
    QCOMPARE(args->unknown({"b0"}), QStringList{"--typo"});
    QVERIFY(!args->requiredNumber("b0").ok());
    QVERIFY(!args->requiredNumber("a1").ok());
  }
};

QTEST_GUILESS_MAIN(TstCliArgs)
#include "tst_cli_args.moc"
