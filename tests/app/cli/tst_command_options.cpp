// The option parser every reachstim-cli command shares (CommandOptions over QCommandLineParser): what it
// takes, what it refuses and the error lines it gives.
#include "app/cli/command_options.h"

#include <QtTest>

#include <memory>

using reachstim::cli::CommandOptions;
using Request = CommandOptions::Request;

namespace {

// The options of a small command: two values, a flag and an optional "check" word.
// (QCommandLineParser can be neither copied nor moved, hence the pointer.)
std::unique_ptr<CommandOptions> options(const QStringList& arguments, bool withPositional = false) {
  auto o = std::make_unique<CommandOptions>("demo", "demo --angles TU,PU,TF [--repeat N]   a demo command",
                                            arguments);
  o->addOption("angles", "TU,PU,TF", "three angles");
  o->addOption("repeat", "N", "how often");
  o->addFlag("no-slip-correction", "a switch");
  if (withPositional) {
    o->addPositional("check", "the action");
  }
  return o;
}

std::string errorOf(const QStringList& arguments, bool withPositional = false) {
  auto parsed = options(arguments, withPositional)->parseArguments();
  return parsed ? std::string("(parsed)") : parsed.error();
}

}  // namespace

class TstCommandOptions : public QObject {
  Q_OBJECT
 private slots:
  void parsesValuesAndFlags() {
    const auto o = options({"--angles", "1,2,3", "--no-slip-correction", "--repeat", "5"});
    QCOMPARE(o->parseArguments().value(), Request::Run);
    QCOMPARE(o->value("angles"), QString("1,2,3"));
    QVERIFY(o->has("no-slip-correction"));
    QCOMPARE(o->number("repeat", 1).value(), 5.0);
    QVERIFY(o->positional().isEmpty());
  }
  void absentOptionsGiveTheFallbackOrAnErrorNamingThem() {
    const auto o = options({});
    QVERIFY(o->parseArguments().ok());
    QVERIFY(!o->has("no-slip-correction"));
    QCOMPARE(o->value("angles", "fallback"), QString("fallback"));
    QCOMPARE(o->number("repeat", 7).value(), 7.0);
    QCOMPARE(o->required("angles").error(), std::string("missing required option --angles"));
    QCOMPARE(o->requiredNumber("repeat").error(), std::string("missing required option --repeat"));
    QCOMPARE(o->triple("angles").error(), std::string("missing required option --angles"));
  }
  void valuesStartingWithADashAreValues() {
    const auto o = options({"--angles", "-0.1, -0.2,3e-1", "--repeat", "-2"});
    QVERIFY(o->parseArguments().ok());
    const auto v = o->triple("angles");
    QVERIFY(v.ok());
    QCOMPARE(v.value()[0], -0.1);
    QCOMPARE(v.value()[1], -0.2);
    QCOMPARE(v.value()[2], 0.3);
    QCOMPARE(o->number("repeat", 1).value(), -2.0);
    const auto withEquals = options({"--angles=-1,0,0"});
    QVERIFY(withEquals->parseArguments().ok());
    QCOMPARE(withEquals->triple("angles").value()[0], -1.0);
  }
  void badNumbersAndTriplesNameTheOption() {
    const auto o = options({"--angles", "1,x,2", "--repeat", "abc"});
    QVERIFY(o->parseArguments().ok());
    QCOMPARE(o->number("repeat", 1).error(), std::string("option --repeat needs a finite number, got 'abc'"));
    QCOMPARE(o->triple("angles").error(), std::string("option --angles: 'x' is not a finite number"));
    QVERIFY(!reachstim::cli::parseTriple("1,2").ok());
    QVERIFY(!reachstim::cli::parseTriple("1,nan,2").ok());
    const auto inf = options({"--repeat", "inf"});
    QVERIFY(inf->parseArguments().ok());
    QVERIFY(!inf->requiredNumber("repeat").ok());
  }
  void refusesUnknownOptionsAsTyped() {
    QCOMPARE(errorOf({"--angles", "1,2,3", "--typo", "1"}), std::string("unknown option --typo"));
    QCOMPARE(errorOf({"--typo", "--other"}), std::string("unknown option --typo, --other"));
    // Single-dash words are not options here (no "-angles" for "--angles"); the error shows the word.
    QCOMPARE(errorOf({"-angles", "1,2,3"}), std::string("unknown option -angles"));
    QCOMPARE(errorOf({"-1.5"}), std::string("unknown option -1.5"));
  }
  void refusesAMissingValueAndStrayArguments() {
    QCOMPARE(errorOf({"--repeat", "2", "--angles"}), std::string("option --angles needs a value"));
    QCOMPARE(errorOf({"stray"}), std::string("unexpected argument 'stray'"));
    QCOMPARE(errorOf({"--no-slip-correction", "yes"}), std::string("unexpected argument 'yes'"));
    QCOMPARE(errorOf({"--no-slip-correction=yes"}),
             std::string("unexpected value after '--no-slip-correction'"));
    QCOMPARE(errorOf({"check", "more"}, true), std::string("unexpected argument 'more'"));
    const auto o = options({"--repeat", "2", "check"}, true);
    QVERIFY(o->parseArguments().ok());
    QCOMPARE(o->positional(), QStringList{"check"});
  }
  void helpListsTheUsageAndEveryOption() {
    for (const QString& help : {QString("--help"), QString("-h")}) {
      const auto o = options({"--repeat", "2", help}, true);
      QCOMPARE(o->parseArguments().value(), Request::Help);
      const QStringList lines = o->helpText().split('\n');
      QCOMPARE(lines.value(0), QString("usage: reachstim-cli demo --angles TU,PU,TF [--repeat N]"));
      QCOMPARE(lines.value(1), QString("a demo command"));
      for (const char* expected : {"--angles TU,PU,TF", "--repeat N", "--no-slip-correction", "-h, --help"}) {
        QVERIFY2(o->helpText().contains(expected), expected);
      }
      QVERIFY(lines.filter("  check").first().contains("the action"));
      QVERIFY(lines.filter("  --repeat N").first().contains("how often"));
    }
    // An option's value is never taken for --help.
    const auto value = options({"--angles", "--help"});
    QCOMPARE(value->parseArguments().value(), Request::Run);
    QCOMPARE(value->value("angles"), QString("--help"));
  }
};

QTEST_GUILESS_MAIN(TstCommandOptions)
#include "tst_command_options.moc"
