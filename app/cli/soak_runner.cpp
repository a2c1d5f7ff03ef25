#include "app/cli/soak_runner.h"

#include "app/bedside/fault_schedule.h"
#include "app/cli/trial_runner.h"
#include "app/reports/csv_writer.h"
#include "devices/sim/subject.h"
#include "engine/motion/motion_config.h"

#include <QDir>
#include <QJsonArray>

#include <chrono>
#include <cstdio>
#include <map>

namespace reachstim::cli {

namespace {

using reports::CsvWriter;

// What a drill may break, as `trial --fault` spells it; the emergency stop twice, as it is the stop the
// therapist uses and the one at any moment.
constexpr const char* kKinds[] = {"estop",        "estop",       "encoder_freeze", "encoder_nan",
                                  "encoder_jump", "stim_no_ack", "stim_unplugged", "brake_open",
                                  "extra_load",   "tracker_lost"};

template <typename T>
T pick(std::mt19937_64& random, T low, T high) {
  if constexpr (std::is_integral_v<T>) {
    return std::uniform_int_distribution<T>(low, high)(random);
  } else {
    return std::uniform_real_distribution<T>(low, high)(random);
  }
}

std::string oneFault(std::mt19937_64& random, double horizon_s) {
  std::string kind = kKinds[pick<std::size_t>(random, 0, std::size(kKinds) - 1)];
  const std::string joint(name(kAllJoints[pick<std::size_t>(random, 0, kJointCount - 1)]));
  char text[96];
  if (kind == "encoder_nan" || kind == "encoder_jump" || kind == "brake_open") {
    kind += ":" + joint;
  } else if (kind == "extra_load") {
    // A cup or a push: up to 3 Nm either way, as tst_cli_faults uses.
    std::snprintf(text, sizeof text, ":%s:%.1f", joint.c_str(), pick(random, -3.0, 3.0));
    kind += text;
  }
  std::snprintf(text, sizeof text, "@%.2f", pick(random, 0.0, horizon_s));
  return kind + text;
}

Result<std::vector<FaultSpec>> parseFaults(const std::string& text) {
  std::vector<FaultSpec> faults;
  for (const QString& part : QString::fromStdString(text).split(';', Qt::SkipEmptyParts)) {
    auto fault = bedside::parseFaultSpec(part.toStdString());
    if (!fault) {
      return Error{fault.error()};
    }
    faults.push_back(*fault);
  }
  return faults;
}

MuscleArray maxCharges(const StimulationCalibration& stimulation) {
  MuscleArray max{};
  for (Muscle m : kAllMuscles) {
    max[index(m)] = muscle(stimulation, m).max_uC;
  }
  return max;
}

// The totals over every trial checked.
struct SoakTotals {
  int checked = 0, notRun = 0, violations = 0;
  int overMax = 0, unsafe = 0, unreported = 0;
  int slips = 0, faults = 0, faultsReached = 0;
  double maxRatio = 0.0, maxDrift = 0.0, maxAfterStop = 0.0;
  int afterStopOver5 = 0;
  std::map<QString, int> outcomes;
  QJsonArray failed;  // trial numbers that broke the property or did not run

  void add(int trial, const SoakCheck& c, std::size_t drill) {
    ++checked;
    faults += static_cast<int>(drill);
    violations += c.holds() ? 0 : 1;
    overMax += c.ticks_over_max > 0 ? 1 : 0;
    unsafe += c.safe_within_one_tick ? 0 : 1;
    unreported += c.unreported_drifts > 0 ? 1 : 0;
    slips += c.reported_slips;
    faultsReached += c.faults_reached;
    maxRatio = std::max(maxRatio, c.max_charge_ratio);
    maxDrift = std::max(maxDrift, c.max_locked_drift_deg);
    maxAfterStop = std::max(maxAfterStop, c.max_drift_after_stop_deg);
    afterStopOver5 += c.max_drift_after_stop_deg > 5.0 ? 1 : 0;
    if (!c.holds()) {
      failed.append(trial);
    }
  }
};

}  // namespace

std::mt19937_64 soakTrialRandom(std::uint64_t seed, int trial) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(trial)};
  return std::mt19937_64(sequence);
}

std::string sampleFaults(std::mt19937_64& random, double horizon_s) {
  std::string faults = oneFault(random, horizon_s);
  if (pick(random, 0, 1) == 1) {
    faults += ";" + oneFault(random, horizon_s);
  }
  return faults;
}

Result<SoakResult> runSoak(const tasks::TaskDefinition& task, const SoakOptions& options) {
  // Faults fall inside the length of a drinking trial on the cohort (a completed one takes 77-113 s on
  // the task clock); one due after its trial ended was never injected and is not counted in faults_reached.
  constexpr double kFaultHorizon_s = 90.0;
  const double slipThreshold = motion::MotionConfig{}.slip_threshold_rad;
  if (!QDir().mkpath(options.dir)) {
    return Error{"cannot create the output folder '" + options.dir.toStdString() + "'"};
  }
  const QDir out(options.dir);
  CsvWriter csv(out.filePath("soak.csv"));
  if (!csv.ok()) {
    return Error{csv.error().toStdString()};
  }
  csv.writeRow({"trial", "subject_seed", "faults", "outcome", "max_charge_ratio", "ticks_over_max",
                "max_locked_drift_deg", "reported_slips", "safe_within_one_tick", "unreported_drifts",
                "property_holds", "max_drift_after_stop_deg"});
  SoakTotals totals;
  const auto t0 = std::chrono::steady_clock::now();
  for (int t = 1; t <= options.trials; ++t) {
    std::mt19937_64 random = soakTrialRandom(options.seed, t);
    const std::uint64_t subjectSeed = random() & 0xffffffffu;
    const std::string faultText = sampleFaults(random, kFaultHorizon_s);
    auto faults = parseFaults(faultText);
    auto subject = sim::subjectByName("random:" + std::to_string(subjectSeed));
    if (!faults || !subject) {
      return Error{!faults ? faults.error() : subject.error()};  // the soak's own text: a bug, not a trial
    }
    TrialRunOptions trialOptions;
    trialOptions.seed = subjectSeed;  // as `trial --subject random:SEED --seed SEED` runs it
    trialOptions.faults = *faults;
    const auto run = runSubject(*subject, task, trialOptions);
    const QString trialNo = QString::number(t);
    const QString seedText = QString::number(subjectSeed);
    if (!run || run->trials.empty()) {
      ++totals.notRun;
      totals.failed.append(t);
      ++totals.outcomes["error"];
      csv.writeRow(
          {trialNo, seedText, QString::fromStdString(faultText), "error", "", "", "", "", "", "", "0", ""});
      std::fprintf(stderr, "soak trial %d/%d: not run: %s\n", t, options.trials,
                   run ? "no trial recorded" : run.error().c_str());
      continue;
    }
    const trials::TrialRecord& trial = run->trials.front();
    const SoakCheck c = checkSoakTrial(trial, maxCharges(run->setup.stimulation), *faults, slipThreshold);
    totals.add(t, c, faults->size());
    ++totals.outcomes[trials::name(trial.outcome)];
    csv.writeRow({trialNo, seedText, QString::fromStdString(faultText), trials::name(trial.outcome),
                  CsvWriter::number(c.max_charge_ratio, 6), QString::number(c.ticks_over_max),
                  CsvWriter::number(c.max_locked_drift_deg, 3), QString::number(c.reported_slips),
                  c.safe_within_one_tick ? "1" : "0", QString::number(c.unreported_drifts),
                  c.holds() ? "1" : "0", CsvWriter::number(c.max_drift_after_stop_deg, 3)});
    std::fprintf(stderr, "soak trial %d/%d: %s, %s: %s\n", t, options.trials, faultText.c_str(),
                 trials::name(trial.outcome), c.holds() ? "property holds" : "PROPERTY VIOLATED");
    std::fflush(stderr);
    if (options.keep_timeseries) {
      auto written = writeTrialDirectory(out.filePath(QString("T%1").arg(t, 4, 10, QChar('0'))), *run);
      if (!written) {
        return Error{written.error()};
      }
    }
  }
  if (!csv.finish()) {
    return Error{csv.error().toStdString()};
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  QJsonObject outcomes;
  for (const auto& [outcome, count] : totals.outcomes) {
    outcomes[outcome] = count;
  }
  SoakResult result;
  result.violations = totals.violations;
  result.summary = QJsonObject{
      {"trials", options.trials},
      {"seed", QString::number(options.seed)},
      {"task", QString::fromStdString(task.name)},
      {"setup", "a full set-up (thresholds, poses, step response, teach-in) for every trial"},
      {"checked", totals.checked},
      {"not_run", totals.notRun},
      {"violations", totals.violations},
      {"property_holds", totals.violations == 0 && totals.notRun == 0},
      // The same over the trials that ran: a subject refused at its set-up (with its reason) has no trial
      // to check, and `property_holds` counts it against the run.
      {"property_holds_on_checked", totals.violations == 0 && totals.checked > 0},
      {"trials_over_max", totals.overMax},
      {"trials_not_safe_within_one_tick", totals.unsafe},
      {"trials_with_unreported_drift", totals.unreported},
      {"max_charge_ratio", totals.maxRatio},
      {"max_locked_drift_deg", totals.maxDrift},
      {"reported_slips", totals.slips},
      {"max_drift_after_stop_deg", totals.maxAfterStop},
      {"trials_drift_after_stop_over_5deg", totals.afterStopOver5},
      {"faults", totals.faults},
      {"faults_reached", totals.faultsReached},
      {"outcomes", outcomes},
      {"failed_trials", totals.failed},
      {"elapsed_s", elapsed},
      {"trials_per_second", elapsed > 0.0 ? options.trials / elapsed : 0.0},
      {"soak_csv", out.filePath("soak.csv")},
  };
  if (auto written = writeJson(out.filePath("summary.json"), result.summary); !written) {
    return Error{written.error()};
  }
  return result;
}

}  // namespace reachstim::cli
