#include "app/reports/patient_progress.h"

#include "app/reports/trial_summary.h"

#include <QtNumeric>

namespace reachstim::reports {

namespace {

// Newest good calibration of the session that has stimulation ranges.
std::optional<StimulationCalibration> sessionRanges(const std::vector<storage::Calibration>& calibrations) {
  for (auto it = calibrations.rbegin(); it != calibrations.rend(); ++it) {
    if (it->good) {
      if (auto ranges = stimulationRanges(it->result)) {
        return ranges;
      }
    }
  }
  return std::nullopt;
}

double orNaN(double value, int count) {
  return count > 0 ? value : qQNaN();
}

}  // namespace

std::optional<StimulationCalibration> stimulationRanges(const QJsonObject& calibrationResult) {
  const QJsonObject stimulation = calibrationResult.value("stimulation").toObject();
  StimulationCalibration ranges{};
  for (Muscle m : kAllMuscles) {
    const QJsonObject entry = stimulation.value(QString::fromUtf8(name(m).data())).toObject();
    const QJsonValue threshold = entry.value("threshold_uC");
    const QJsonValue max = entry.value("max_uC");
    if (!threshold.isDouble() || !max.isDouble() || !(max.toDouble() > threshold.toDouble())) {
      return std::nullopt;
    }
    ranges[index(m)] = MuscleCalibration{threshold.toDouble(), max.toDouble()};
  }
  return ranges;
}

SessionProgress sessionProgress(const storage::SessionInfo& session,
                                const std::vector<trials::TrialRecord>& trials,
                                const std::optional<StimulationCalibration>& ranges) {
  SessionProgress p;
  p.session_id = session.id;
  p.date = session.date;
  p.trials = static_cast<int>(trials.size());
  std::vector<trials::TrialRecord> completed;
  for (const trials::TrialRecord& t : trials) {
    if (t.outcome == trials::TrialOutcome::Completed) {
      completed.push_back(t);
      p.movements += static_cast<int>(t.movements.size());
    }
  }
  p.completed = static_cast<int>(completed.size());
  const trials::ErrorSummary exo = positionFigures(completed, trials::ErrorSource::Exoskeleton).all;
  const trials::ErrorSummary tracker = positionFigures(completed, trials::ErrorSource::Tracker).all;
  p.exo_error_m = orNaN(exo.mean_distance_m, exo.count);
  p.tracker_error_m = orNaN(tracker.mean_distance_m, tracker.count);
  p.task_time_s = orNaN(trials::summarizeDurations(completed).total_mean_s, p.completed);

  double charge = 0.0;
  double level = 0.0;
  double dose = 0.0;
  int stimulated = 0;
  for (const trials::TrialRecord& t : completed) {
    for (const TelemetryRecord& s : t.samples) {
      if (s.movement < 0) {
        continue;
      }
      for (Muscle m : kAllMuscles) {
        const double q = s.charge_uC[index(m)];
        if (!(q > 0.0)) {
          continue;
        }
        ++stimulated;
        charge += q;
        dose += q * kSamplePeriod;
        if (ranges) {
          const MuscleCalibration& c = muscle(*ranges, m);
          level += (q - c.threshold_uC) / (c.max_uC - c.threshold_uC);
        }
      }
    }
  }
  p.mean_charge_uC = orNaN(charge / std::max(stimulated, 1), stimulated);
  p.stimulation_level = ranges ? orNaN(level / std::max(stimulated, 1), stimulated) : qQNaN();
  p.charge_per_movement_uCs = orNaN(dose / std::max(p.movements, 1), p.movements);
  return p;
}

Result<std::vector<SessionProgress>> patientProgress(storage::TrialStore& store, const QString& patientCode) {
  auto patient = store.patientByCode(patientCode);
  if (!patient) {
    return Error{patient.error()};
  }
  if (!patient->has_value()) {
    return Error{"no patient with the code '" + patientCode.toStdString() + "'"};
  }
  auto sessions = store.sessionsOf((*patient)->id);
  if (!sessions) {
    return Error{sessions.error()};
  }
  std::vector<SessionProgress> rows;
  std::optional<StimulationCalibration> ranges;  // carried forward from earlier sessions
  for (const storage::SessionInfo& session : *sessions) {
    auto calibrations = store.calibrationsOf(session.id);
    auto trials = calibrations ? store.trials(session.id)
                               : Result<std::vector<storage::TrialInfo>>(Error{calibrations.error()});
    if (!trials) {
      return Error{trials.error()};
    }
    if (auto own = sessionRanges(*calibrations)) {
      ranges = own;
    }
    std::vector<trials::TrialRecord> records;
    for (const storage::TrialInfo& t : *trials) {
      auto record = store.loadTrial(t.id);
      if (!record) {
        return Error{record.error()};
      }
      records.push_back(std::move(*record));
    }
    rows.push_back(sessionProgress(session, records, ranges));
  }
  return rows;
}

}  // namespace reachstim::reports
