// reachstim-cli trial --subject S1|random:SEED --task drinking [--repeat 5] [--seed N] [--controller
// paper|reachstim] [--no-slip-correction] [--no-tracker-correction] [--no-learning] [--rest S]
// [--fatigue-factor X] [--reidentify off|auto]
// [--realtime] [--fault KIND@T ...]
//                    [--calibration calibration.json] [--db FILE [--patient CODE [--date YYYY-MM-DD]]]
//                    --out DIR
// The whole set-up and then the task on the virtual patient, without a display, the user's confirmations
// answered automatically; the report files go into DIR and the summary to stdout.
// With --stimulator SPEC --exoskeleton SPEC --calibration FILE [--object NAME=X,Y,Z ...] the task runs on
// those devices instead, on the wall clock (hardware_trial.h). --tracker SPEC puts a camera in place of
// the backend's tracker for the trials (app/backends/tracker_spec.h).
#include "app/backends/tracker_spec.h"
#include "app/bedside/fault_schedule.h"
#include "app/bedside/files/calibration_json.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_options.h"
#include "app/cli/hardware_trial.h"
#include "app/cli/trial_runner.h"
#include "app/task_files/task_library.h"
#include "devices/sim/subject.h"

#include <QCoreApplication>

#include <cmath>
#include <cstdio>

namespace reachstim::cli {

int runTrialCommand(CommandOptions& args) {
  const QString& command = args.command();
  args.addOption(
      "subject", "S1..S5|random:SEED",
      QCoreApplication::translate(
          "Cli",
          "the virtual patient (default S1); random:SEED is R01 of study --cohort random --seed SEED"));
  args.addOption(
      "task", "NAME",
      QCoreApplication::translate(
          "Cli", "drinking (default), alarm_button, touch_body_spot, move_object or return_to_rest"));
  args.addOption("repeat", "N", QCoreApplication::translate("Cli", "trials, 1 to 100 (default 1)"));
  args.addOption("seed", "N",
                 QCoreApplication::translate(
                     "Cli", "seed of the virtual patient, a non-negative whole number (default 1)"));
  args.addFlag("no-slip-correction", QCoreApplication::translate(
                                         "Cli", "the paper's controller, without the brake-slip correction"));
  addControllerOption(args);
  addTrackerCorrectionFlag(args);
  addCalibrationPosesOption(args);
  args.addFlag("no-learning",
               QCoreApplication::translate(
                   "Cli",
                   "each repetition starts the rotation and elbow from the paper's rule, not from what "
                   "the earlier repetitions of the same movement needed"));
  args.addOption(
      "rest", "S",
      QCoreApplication::translate(
          "Cli", "rest between trials in seconds, 0 to 600 (default 60; shorter rests tire the muscles)"));
  args.addOption("fatigue-factor", "X",
                 QCoreApplication::translate("Cli",
                                             "the virtual patient tires X times faster and recovers X times "
                                             "slower, 1 to 20 (default 1)"));
  args.addOption("reidentify", "off|auto",
                 QCoreApplication::translate(
                     "Cli",
                     "auto: when the fatigue watch warns, identify the shoulder's step response again "
                     "before the next trial (default off)"));
  args.addFlag("realtime", QCoreApplication::translate(
                               "Cli", "run the trials at 25 Hz wall clock through the real-time runner"));
  args.addOption("calibration", "FILE",
                 QCoreApplication::translate("Cli", "start from an earlier set-up (a calibration.json)"));
  args.addOption("db", "FILE",
                 QCoreApplication::translate("Cli", "record every trial into this database while it runs"));
  args.addOption(
      "patient", "CODE",
      QCoreApplication::translate("Cli", "with --db: store the run as one session of this patient"));
  args.addOption("date", "YYYY-MM-DD",
                 QCoreApplication::translate("Cli", "with --patient: the session's date (default today)"));
  args.addOption(
      "stimulator", "SPEC",
      QCoreApplication::translate(
          "Cli",
          "run on this stimulator (rehastim1:PORT, rehastim2:PORT or rehamove3:PORT); needs --exoskeleton "
          "and --calibration"));
  args.addOption("exoskeleton", "SPEC",
                 QCoreApplication::translate("Cli", "run on this exoskeleton (exoboard:PORT[@BAUD])"));
  args.addOption("tracker", "SPEC",
                 QCoreApplication::translate(
                     "Cli",
                     "the camera that sees the hand and the objects during the trials (kinect1[:DIR] "
                     "or replay:DIR; docs/CAMERA_TRACKER.md)"));
  args.addOption(
      "object", "NAME=X,Y,Z",
      QCoreApplication::translate(
          "Cli", "with hardware: where an object of the task stands (global frame, m); repeatable"));
  args.addOption("fault", "KIND@T",
                 QCoreApplication::translate(
                     "Cli",
                     "a fault drill on the virtual patient at T s of the task clock; repeatable (KIND: "
                     "estop, encoder_freeze, encoder_nan, encoder_jump, stim_no_ack, stim_unplugged, "
                     "brake_open:JOINT, extra_load:JOINT:NM, tracker_lost; docs/SAFETY.md)"));
  args.addOption("link", "udp:HOST:PORT",
                 QCoreApplication::translate(
                     "Cli",
                     "listen for the MUNDUS central controller's datagrams during the task (runs on the wall "
                     "clock; docs/MODULE_LINK.md)"));
  args.addOption(
      "link-key", "FILE",
      QCoreApplication::translate(
          "Cli", "with --link: the HMAC-SHA256 key (the file's bytes without a trailing newline)"));
  args.addOption("out", "DIR", QCoreApplication::translate("Cli", "folder for the report files"));
  if (auto exit = args.parse()) {
    return *exit;
  }
  auto out = args.required("out");
  auto repeat = args.number("repeat", 1);
  auto seed = args.number("seed", 1);
  auto rest = args.number("rest", 60);
  auto fatigueFactor = args.number("fatigue-factor", 1);
  if (!out || !repeat || !seed || !rest || !fatigueFactor) {
    return fail(command, !out      ? out.error()
                         : !repeat ? repeat.error()
                         : !seed   ? seed.error()
                         : !rest   ? rest.error()
                                   : fatigueFactor.error());
  }
  if (*fatigueFactor < 1 || *fatigueFactor > 20) {
    return fail(command, "--fatigue-factor must be 1 to 20");
  }
  if (*rest < 0 || *rest > 600) {
    return fail(command, "--rest must be 0 to 600 seconds");
  }
  if (*repeat < 1 || *repeat > 100 || *repeat != std::floor(*repeat)) {
    return fail(command, "--repeat must be a whole number from 1 to 100");
  }
  if (*seed < 0 || *seed != std::floor(*seed)) {
    return fail(command, "--seed must be a non-negative whole number");
  }
  auto named = sim::subjectByName(args.value("subject", "S1").toStdString());
  if (!named) {
    return fail(command, named.error());
  }
  sim::SubjectParams subjectParams = *named;
  // A fatiguing subject for the fatigue watch (VIRTUAL_PATIENT.md 1.4): the muscles' time constants scaled.
  for (auto& m : subjectParams.muscles) {
    m.fatigue_time_s /= *fatigueFactor;
    m.recovery_time_s *= *fatigueFactor;
  }
  const sim::SubjectParams* subject = &subjectParams;
  auto task = task_files::loadTaskResource(args.value("task", "drinking"));
  if (!task) {
    return fail(command, task.error());
  }
  TrialRunOptions options;
  options.repeat = static_cast<int>(*repeat);
  options.seed = static_cast<std::uint64_t>(*seed);
  if (const auto read = readControllerChoices(args, options); !read) {
    return fail(command, read.error());
  }
  options.rest_between_trials_s = *rest;
  const QString reidentify = args.value("reidentify", "off");
  if (reidentify != "off" && reidentify != "auto") {
    return fail(command, "--reidentify must be off or auto, not '" + reidentify.toStdString() + "'");
  }
  options.reidentify_auto = reidentify == "auto";
  options.realtime = args.has("realtime");
  options.tracker = args.value("tracker").toStdString();
  if (auto spec = backends::parseTrackerSpec(options.tracker); args.has("tracker") && !spec) {
    return fail(command, "--tracker: " + spec.error());
  }
  options.database = args.value("db");
  options.patient = args.value("patient").trimmed();
  if ((args.has("patient") || args.has("date")) && options.database.isEmpty()) {
    return fail(command, "--patient and --date need --db FILE");
  }
  if (args.has("date") && options.patient.isEmpty()) {
    return fail(command, "--date needs --patient CODE (it dates the patient's session)");
  }
  if (args.has("patient") && options.patient.isEmpty()) {
    return fail(command, "--patient needs a (pseudonymised) code");
  }
  if (args.has("date")) {
    options.session_date = QDate::fromString(args.value("date"), Qt::ISODate);
    if (!options.session_date.isValid()) {
      return fail(command,
                  "--date must be a date YYYY-MM-DD, not '" + args.value("date").toStdString() + "'");
    }
  }
  if (args.has("calibration")) {
    auto calibration = bedside::readCalibrationFile(args.value("calibration"));
    if (!calibration) {
      return fail(command, calibration.error());
    }
    options.calibration = *calibration;
  }
  for (const QString& given : args.values("object")) {
    const qsizetype equals = given.indexOf('=');
    auto position = parseTriple(equals > 0 ? given.mid(equals + 1) : QString());
    if (equals <= 0 || !position) {
      return fail(command, "--object must be NAME=X,Y,Z (global frame, m), not '" + given.toStdString() +
                               "'" + (equals > 0 ? ": " + position.error() : std::string()));
    }
    options.objects[given.left(equals).toStdString()] = *position;
  }
  for (const QString& given : args.values("fault")) {
    auto fault = bedside::parseFaultSpec(given.toStdString());
    if (!fault) {
      return fail(command, "--fault: " + fault.error());
    }
    options.faults.push_back(*fault);
  }
  if (args.has("link-key") && !args.has("link")) {
    return fail(command, "--link-key needs --link udp:HOST:PORT");
  }
  std::unique_ptr<link::LinkListener> listener;
  if (args.has("link")) {
    auto spec = link::linkSpecFromOptions(args.value("link"), args.value("link-key"));
    if (!spec) {
      return fail(command, spec.error());
    }
    auto opened = link::LinkListener::open(*spec);
    if (!opened) {
      return fail(command, opened.error());
    }
    listener = std::move(opened.value());
    options.link = listener.get();
    std::fprintf(stderr, "link: listening on udp:%s:%u\n", spec->host.c_str(), listener->port());
  }
  if (args.has("stimulator") || args.has("exoskeleton")) {
    if (!options.faults.empty()) {
      return fail(command,
                  "--fault: faults are drills for the virtual patient (not with --stimulator or "
                  "--exoskeleton)");
    }
    if (!args.has("stimulator") || !args.has("exoskeleton")) {
      return fail(command, "a trial on hardware needs both --stimulator SPEC and --exoskeleton SPEC");
    }
    if (!options.calibration) {
      return fail(command,
                  "with --stimulator and --exoskeleton the trial starts from a set-up: give --calibration "
                  "calibration.json (the set-up needs a therapist's hands)");
    }
    if (options.repeat != 1) {
      return fail(command,
                  "with hardware --repeat must be 1 (the rest between trials runs on the virtual clock)");
    }
    if (const auto missing = missingObjects(*task, options.objects);
        !missing.empty() && options.tracker.empty()) {
      return fail(command, "task '" + task->name + "' needs the position of '" + missing.front() +
                               "' (no camera): give --object " + missing.front() +
                               "=X,Y,Z (global frame, m)");
    }
    return runHardwareTrial({args.value("stimulator").toStdString(), args.value("exoskeleton").toStdString(),
                             options.tracker, subject->name, *out},
                            *task, options);
  }
  auto run = runSubject(*subject, *task, options);
  if (!run) {
    std::fprintf(stderr, "reachstim-cli trial: %s\n", run.error().c_str());
    return 1;  // the run failed, not the input
  }
  auto summary = writeTrialDirectory(*out, *run, options.link);
  if (!summary) {
    return fail(command, summary.error());
  }
  return printJson(*summary);
}

}  // namespace reachstim::cli
