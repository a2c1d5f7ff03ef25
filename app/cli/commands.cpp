#include "app/cli/commands.h"

#include <QCoreApplication>

namespace reachstim::cli {

// Declarations of the command entry points (one file each).
int runIdentifyCommand(CommandOptions& options);
int runDesignCommand(CommandOptions& options);
int runFkCommand(CommandOptions& options);
int runIkCommand(CommandOptions& options);
int runCalibrateCommand(CommandOptions& options);
int runTrialCommand(CommandOptions& options);
int runStudyCommand(CommandOptions& options);
int runExportCommand(CommandOptions& options);
int runDbCommand(CommandOptions& options);
int runReportCommand(CommandOptions& options);
int runProgressCommand(CommandOptions& options);
int runEmulateCommand(CommandOptions& options);
int runStimCommand(CommandOptions& options);
int runSoakCommand(CommandOptions& options);
int runTrackCommand(CommandOptions& options);

namespace {
// Register new commands here, in the order "help" lists them.
constexpr Command kCommands[] = {
    {"help", "help", QT_TRANSLATE_NOOP("Cli", "list the commands"), nullptr},
    {"identify", "identify --step STEP.csv [--delay 6]",
     QT_TRANSLATE_NOOP("Cli", "ARX model (eq. 7) by instrumental variables"), runIdentifyCommand},
    {"design", "design --b0 B --a1 A1 --a2 A2 [--tr1 --d1 --tr2 --d2]",
     QT_TRANSLATE_NOOP("Cli", "pole-placement RST design"), runDesignCommand},
    {"fk", "fk --params P.json --angles TU,PU,TF",
     QT_TRANSLATE_NOOP("Cli", "hand position (m) for angles (rad)"), runFkCommand},
    {"ik", "ik --params P.json --target X,Y,Z",
     QT_TRANSLATE_NOOP("Cli", "angles (rad) for a hand position (m)"), runIkCommand},
    {"calibrate", "calibrate --poses POSES.csv",
     QT_TRANSLATE_NOOP("Cli", "9-parameter kinematic calibration"), runCalibrateCommand},
    {"trial",
     "trial --subject S1 --task drinking [--repeat 5] [--seed N] [--controller paper|reachstim] "
     "[--no-slip-correction] [--no-tracker-correction] [--calibration-poses resting|held] [--no-learning] "
     "[--rest S] [--fatigue-factor X] "
     "[--reidentify off|auto] [--realtime] "
     "[--calibration FILE] [--db FILE [--patient CODE [--date YYYY-MM-DD]]] "
     "[--stimulator SPEC --exoskeleton SPEC --calibration FILE [--object NAME=X,Y,Z]] [--tracker SPEC] "
     "--out DIR",
     QT_TRANSLATE_NOOP("Cli", "headless trials on a virtual patient, with their report files"),
     runTrialCommand},
    {"study",
     "study [--controller paper|reachstim] [--no-slip-correction] [--no-tracker-correction] "
     "[--calibration-poses resting|held] [--repeat 5] [--seed N] --out DIR",
     QT_TRANSLATE_NOOP("Cli", "S1-S5 x 5 trials, Tables 2-4"), runStudyCommand},
    {"export", "export --db FILE (--trial last|ID | --session ID) --out DIR",
     QT_TRANSLATE_NOOP("Cli", "stored trial(s) as report files"), runExportCommand},
    {"db", "db check --db FILE",
     QT_TRANSLATE_NOOP("Cli", "schema version and integrity of a database (exit 1 if damaged)"),
     runDbCommand},
    {"report", "report --db FILE --session ID|last --out FILE.pdf",
     QT_TRANSLATE_NOOP("Cli", "PDF session report (tables, angle/charge plots)"), runReportCommand, true},
    {"progress", "progress --db FILE --patient CODE --out DIR",
     QT_TRANSLATE_NOOP("Cli", "progress.csv and progress.pdf across sessions"), runProgressCommand, true},
    {"emulate", "emulate --subject S1 [--seed N] --links DIR",
     QT_TRANSLATE_NOOP(
         "Cli", "the virtual patient behind a RehaStim 1 and the exoskeleton board on pseudo-terminals"),
     runEmulateCommand},
    {"stim", "stim --device rehastim1:PORT --channel N --charge Q --seconds S [--ack-timeout-ms MS]",
     QT_TRANSLATE_NOOP("Cli", "bench check of one channel on a real stimulator (ramp, hold, Stop)"),
     runStimCommand},
    {"soak", "soak --trials N --seed S [--keep-timeseries] --out DIR",
     QT_TRANSLATE_NOOP("Cli", "randomised trials with faults, each checked for the safety property"),
     runSoakCommand},
    {"track", "track --replay DIR --out FILE.csv",
     QT_TRANSLATE_NOOP("Cli", "colour-marker positions (camera frame, m) of a recorded RGB-D sequence"),
     runTrackCommand},
};
}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

QString usageLine(const Command& command) {
  return QString::fromUtf8(command.synopsis) + "   " + QCoreApplication::translate("Cli", command.summary);
}

}  // namespace reachstim::cli
