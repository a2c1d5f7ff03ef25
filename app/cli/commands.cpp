#include "app/cli/commands.h"

namespace reachstim::cli {

// Declarations of the command entry points (one file each).
int runIdentifyCommand(const QStringList& args);
int runDesignCommand(const QStringList& args);
int runFkCommand(const QStringList& args);
int runIkCommand(const QStringList& args);
int runCalibrateCommand(const QStringList& args);
int runTrialCommand(const QStringList& args);
int runStudyCommand(const QStringList& args);
int runExportCommand(const QStringList& args);
int runDbCommand(const QStringList& args);
int runReportCommand(const QStringList& args);
int runProgressCommand(const QStringList& args);

namespace {
// Register new commands here, in the order "help" lists them.
constexpr Command kCommands[] = {
    {"help", "help                      list the commands", nullptr},
    {"identify", "identify --step STEP.csv [--delay 6]   ARX model (eq. 7) by instrumental variables",
     runIdentifyCommand},
    {"design", "design --b0 B --a1 A1 --a2 A2 [--tr1 --d1 --tr2 --d2]  pole-placement RST design",
     runDesignCommand},
    {"fk", "fk --params P.json --angles TU,PU,TF   hand position (m) for angles (rad)", runFkCommand},
    {"ik", "ik --params P.json --target X,Y,Z      angles (rad) for a hand position (m)", runIkCommand},
    {"calibrate", "calibrate --poses POSES.csv            9-parameter kinematic calibration",
     runCalibrateCommand},
    {"trial",
     "trial --subject S1 --task drinking [--repeat 5] [--seed N] [--no-slip-correction] [--realtime] "
     "[--calibration FILE] [--db FILE [--patient CODE [--date YYYY-MM-DD]]] --out DIR",
     runTrialCommand},
    {"study", "study [--no-slip-correction] [--repeat 5] [--seed N] --out DIR   S1-S5 x 5 trials, Tables 2-4",
     runStudyCommand},
    {"export",
     "export --db FILE (--trial last|ID | --session ID) --out DIR   stored trial(s) as report files",
     runExportCommand},
    {"db", "db check --db FILE       schema version and integrity of a database (exit 1 if damaged)",
     runDbCommand},
    {"report",
     "report --db FILE --session ID|last --out FILE.pdf   PDF session report (tables, angle/charge plots)",
     runReportCommand, true},
    {"progress",
     "progress --db FILE --patient CODE --out DIR   progress.csv and progress.pdf across sessions",
     runProgressCommand, true},
};
}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

}  // namespace reachstim::cli
