#include "app/cli/trial_runner.h"

#include "app/backends/simulated_backends.h"
#include "app/backends/tracker_spec.h"
#include "app/bedside/files/calibration_json.h"
#include "app/bedside/headless_bedside.h"
#include "app/bedside/headless_trial.h"
#include "app/bedside/simulated_setup.h"
#include "app/cli/database_recording.h"
#include "app/cli/database_session.h"
#include "app/reports/csv_writer.h"
#include "app/reports/task_success_text.h"
#include "app/reports/trial_files.h"
#include "app/reports/trial_summary.h"
#include "devices/sim/session_variation.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>

#include <algorithm>
#include <cstdio>

namespace reachstim::cli {

namespace {

void progress(const QString& text) {
  std::fprintf(stderr, "%s\n", text.toUtf8().constData());
  std::fflush(stderr);
}

Result<bool> writePoses(const QString& path, const bedside::SetupResult& setup) {
  reports::CsvWriter csv(path);
  csv.writeRow({"theta_u", "phi_u", "theta_f", "x_k", "y_k", "z_k"});
  for (const auto& pose : setup.poses) {
    QStringList row;
    for (int i = 0; i < 3; ++i) {
      row << reports::CsvWriter::number(pose.angles[i], 8);
    }
    for (int i = 0; i < 3; ++i) {
      row << reports::CsvWriter::number(pose.hand_k[i], 8);
    }
    csv.writeRow(row);
  }
  if (!csv.finish()) {
    return Error{csv.error().toStdString()};
  }
  return true;
}

Result<bool> writeStepResponse(const QString& path, const bedside::SetupResult& setup) {
  reports::CsvWriter csv(path);
  csv.writeRow({"charge_uC", "theta_u_rad"});
  for (std::size_t i = 0; i < setup.step_charges.size(); ++i) {
    csv.writeRow({reports::CsvWriter::number(setup.step_charges[i], 6),
                  reports::CsvWriter::number(setup.step_angles[i], 8)});
  }
  if (!csv.finish()) {
    return Error{csv.error().toStdString()};
  }
  return true;
}

}  // namespace

Result<bool> writeJson(const QString& path, const QJsonObject& object) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      file.write(QJsonDocument(object).toJson(QJsonDocument::Indented)) < 0 || !file.flush()) {
    return Error{"cannot write '" + path.toStdString() + "': " + file.errorString().toStdString()};
  }
  return true;
}

void addControllerOption(CommandOptions& args) {
  args.addOption("controller", "paper|reachstim",
                 QCoreApplication::translate(
                     "Cli",
                     "reachstim (default): ours; paper: the paper's controllers with its printed constants, "
                     "no slip correction, lock anticipation or settle watch"));
}

void addTrackerCorrectionFlag(CommandOptions& args) {
  args.addFlag("no-tracker-correction",
               QCoreApplication::translate("Cli",
                                           "our controller without the tracker's final correction of "
                                           "each movement (the paper's never has it)"));
}

void addCalibrationPosesOption(CommandOptions& args) {
  args.addOption("calibration-poses", "resting|held",
                 QCoreApplication::translate(
                     "Cli",
                     "how the set-up's 12 calibration poses carry the arm's weight: resting in the shells "
                     "(ours, the default), or held by the therapist's hands (the paper's; the default with "
                     "--controller paper)"));
}

Result<motion::Controller> controllerOption(const CommandOptions& args) {
  const QString name = args.value("controller", "reachstim");
  if (const auto controller = motion::controllerByName(name.toStdString())) {
    return *controller;
  }
  return Error{"--controller must be 'paper' or 'reachstim', not '" + name.toStdString() + "'"};
}

Result<bool> readControllerChoices(const CommandOptions& args, TrialRunOptions& options) {
  const auto controller = controllerOption(args);
  if (!controller) {
    return Error{controller.error()};
  }
  options.controller = *controller;
  options.slip_correction = !args.has("no-slip-correction");
  options.tracker_correction = !args.has("no-tracker-correction");
  options.learning = !args.has("no-learning");
  if (args.has("calibration-poses")) {
    const QString loading = args.value("calibration-poses");
    if (loading != "resting" && loading != "held") {
      return Error{"--calibration-poses must be 'resting' or 'held', not '" + loading.toStdString() + "'"};
    }
    options.pose_loading =
        loading == "resting" ? setup::PoseLoading::RestingInShells : setup::PoseLoading::CarriedByHands;
  }
  return true;
}

setup::PoseLoading poseLoadingOf(const TrialRunOptions& options) {
  return options.pose_loading.value_or(options.controller == motion::Controller::Paper
                                           ? setup::PoseLoading::CarriedByHands
                                           : setup::PoseLoading::RestingInShells);
}

bool fatigueWarned(const trials::TrialRecord& trial) {
  return std::any_of(trial.events.begin(), trial.events.end(),
                     [](const Event& e) { return e.kind == EventKind::FatigueWarning; });
}

Result<SubjectRun> runSubject(const sim::SubjectParams& subject, const tasks::TaskDefinition& task,
                              const TrialRunOptions& options) {
  sim::SubjectParams s = subject;
  s.seed = options.seed;
  if (!options.patient.isEmpty()) {
    // A stored session of a patient: the virtual patient as it is on that date, after the sessions
    // the database already holds (electrodes placed again, the day's fatigue, training).
    const QDate date = options.session_date.isValid() ? options.session_date : QDate::currentDate();
    auto earlier = earlierSessionCount(options.database, options.patient, date);
    if (!earlier) {
      return Error{earlier.error()};
    }
    s = sim::sessionSubject(s, date.toJulianDay(), *earlier);
    progress(QString("%1: session of %2, after %3 earlier sessions of %4")
                 .arg(QString::fromStdString(s.name), date.toString(Qt::ISODate))
                 .arg(*earlier)
                 .arg(options.patient));
  }
  auto created = sim::VirtualPatient::create(s);
  if (!created) {
    return Error{"virtual patient " + s.name + ": " + created.error()};
  }
  const bedside::Backends backends = backends::simulatedBackends(**created);
  // Opened before the set-up so a bad spec costs no set-up; the set-up keeps the simulated camera.
  auto withCamera = backends::withTracker(backends, options.tracker);
  if (!withCamera) {
    return Error{withCamera.error()};
  }
  SubjectRun run;
  if (options.calibration) {
    run.setup = *options.calibration;
    progress(QString("%1: starting from the given calibration").arg(QString::fromStdString(s.name)));
  } else {
    progress(QString("%1: set-up (thresholds, 12 poses, step response, teach-in)")
                 .arg(QString::fromStdString(s.name)));
    bedside::SimulatedSetupOptions setupOptions;
    setupOptions.pose_loading = poseLoadingOf(options);
    auto setup = bedside::runSimulatedSetup(backends, setupOptions);
    if (!setup) {
      return Error{"set-up of " + s.name + " failed: " + setup.error()};
    }
    run.setup = *setup;
  }
  return runTrials(*withCamera, s.name, run.setup, task, options);
}

Result<SubjectRun> runTrials(const bedside::Backends& backends, const std::string& subject,
                             const bedside::SetupResult& setup, const tasks::TaskDefinition& task,
                             const TrialRunOptions& options) {
  SubjectRun run;
  run.setup = setup;
  progress(QString("%1: set-up done in %2 s (calibration RMS %3 cm, shoulder delay %4, fit %5 %)")
               .arg(QString::fromStdString(subject))
               .arg(run.setup.duration_s, 0, 'f', 0)
               .arg(run.setup.kinematics.rms_m * 100, 0, 'f', 2)
               .arg(run.setup.shoulder.fit.model.delay)
               .arg(run.setup.shoulder.fit.fit_percent, 0, 'f', 1));
  std::array<double, 2> intensities{0.0, 0.0};
  motion::MovementLearning learned;  // carried across the repetitions of this run
  motion::FatigueBaseline fatigueBaseline;
  std::optional<DatabaseRecording> recording;
  if (!options.database.isEmpty()) {
    std::int64_t sessionId = 0;
    if (!options.patient.isEmpty()) {
      auto stored = storeCliSession(options.database,
                                    {options.patient, options.session_date, QString::fromStdString(subject)},
                                    run.setup);
      if (!stored) {
        return Error{stored.error()};
      }
      sessionId = *stored;
    }
    recording.emplace(options.database, sessionId);
  }
  bool reidentified = false;  // before the trial about to run
  for (int t = 1; t <= options.repeat; ++t) {
    if (t > 1) {
      // The user rests with every brake locked and nothing stimulated, through the supervised step.
      bedside::HeadlessBedside(backends, bedside::setupSafetyLimits(run.setup.stimulation))
          .wait(options.rest_between_trials_s);
      reidentified = false;
      if (options.reidentify_auto && fatigueWarned(run.trials.back())) {
        if (auto again = bedside::reidentifyShoulder(backends, run.setup); !again) {
          progress(QString("%1: the shoulder could not be identified again (%2); the old model stays")
                       .arg(QString::fromStdString(subject), QString::fromStdString(again.error())));
        } else {
          reidentified = true;
          ++run.reidentifications;
          progress(QString("%1: shoulder identified again before trial %2 (delay %3, fit %4 %)")
                       .arg(QString::fromStdString(subject))
                       .arg(t)
                       .arg(run.setup.shoulder.fit.model.delay)
                       .arg(run.setup.shoulder.fit.fit_percent, 0, 'f', 1));
        }
      }
    }
    bedside::HeadlessTrialOptions trialOptions;
    trialOptions.subject = subject;
    trialOptions.objects = options.objects;
    trialOptions.faults = options.faults;
    trialOptions.trial = t;
    trialOptions.slip_correction = options.slip_correction;
    trialOptions.tracker_correction = options.tracker_correction;
    trialOptions.controller = options.controller;
    trialOptions.learning = options.learning;
    trialOptions.learned = &learned;
    trialOptions.fatigue_baseline = &fatigueBaseline;
    trialOptions.realtime = options.realtime;
    trialOptions.observer = recording ? &*recording : nullptr;
    trialOptions.commander = options.link;
    trialOptions.seed = options.seed * 1000 + static_cast<std::uint64_t>(t);
    auto trial = bedside::runHeadlessTrial(backends, run.setup, task, trialOptions, intensities);
    if (!trial) {
      return Error{trial.error()};
    }
    double total = 0.0;
    for (const auto& m : trial->movements) {
      total += m.active_s;
    }
    progress(QString("%1 trial %2/%3: %4, %5 movements, %6 s active, task success: %7")
                 .arg(QString::fromStdString(subject))
                 .arg(t)
                 .arg(options.repeat)
                 .arg(trials::name(trial->outcome))
                 .arg(trial->movements.size())
                 .arg(total, 0, 'f', 1)
                 .arg(reports::taskSuccessText(*trial)));
    // Why the safe state was entered, as the therapist would read it on the screen.
    for (const Event& e : trial->events) {
      if (e.kind == EventKind::FatigueWarning) {
        progress(QString("%1 trial %2: fatigue warning at %3 s: %4")
                     .arg(QString::fromStdString(subject))
                     .arg(t)
                     .arg(e.time_s, 0, 'f', 2)
                     .arg(QString::fromUtf8(e.detail.data())));
      }
    }
    for (const Event& e : trial->events) {
      if (e.kind == EventKind::SafetyFault || e.kind == EventKind::EmergencyStop) {
        progress(QString("%1 trial %2: %3 at %4 s: %5")
                     .arg(QString::fromStdString(subject))
                     .arg(t)
                     .arg(QString::fromUtf8(name(e.kind)))
                     .arg(e.time_s, 0, 'f', 2)
                     .arg(QString::fromUtf8(e.detail.data())));
        break;
      }
    }
    run.trials.push_back(std::move(*trial));
    if (reidentified) {  // on record in events.csv, at the trial's start
      auto& events = run.trials.back().events;
      events.insert(events.begin(), Event::make(0.0, EventKind::Info,
                                                "shoulder identified again before this trial (fit %.1f %%)",
                                                run.setup.shoulder.fit.fit_percent));
    }
  }
  return run;
}

Result<QJsonObject> writeTrialDirectory(const QString& dir, const SubjectRun& run,
                                        const link::LinkListener* link) {
  if (!QDir().mkpath(dir)) {
    return Error{"cannot create the output folder '" + dir.toStdString() + "'"};
  }
  const QDir out(dir);
  QString error;
  if (!reports::writeMovementsCsv(out.filePath("movements.csv"), run.trials, &error) ||
      !reports::writeTimeseriesCsv(out.filePath("timeseries.csv"), run.trials, &error) ||
      !reports::writeEventsCsv(out.filePath("events.csv"), run.trials, &error)) {
    return Error{error.toStdString()};
  }
  // poses.csv and step_response.csv are what this session recorded: none when it started from a file.
  std::vector<Result<bool>> written{
      bedside::writeCalibrationFile(out.filePath("calibration.json"), run.setup)};
  if (!run.setup.poses.empty()) {
    written.push_back(writePoses(out.filePath("poses.csv"), run.setup));
    written.push_back(writeStepResponse(out.filePath("step_response.csv"), run.setup));
  }
  for (const auto& result : written) {
    if (!result) {
      return Error{result.error()};
    }
  }
  QJsonObject summary = reports::summaryJson(run.trials);
  summary["calibration_rms_m"] = run.setup.kinematics.rms_m;
  summary["shoulder_delay"] = run.setup.shoulder.fit.model.delay;
  summary["shoulder_fit_percent"] = run.setup.shoulder.fit.fit_percent;
  summary["setup_duration_s"] = run.setup.duration_s;
  if (link) {
    summary["link"] = link::countsJson(link->counts());
  }
  summary["shoulder_reidentifications"] = run.reidentifications;
  if (auto written = writeJson(out.filePath("summary.json"), summary); !written) {
    return Error{written.error()};
  }
  return summary;
}

}  // namespace reachstim::cli
