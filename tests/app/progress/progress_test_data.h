#pragma once
// Three sessions of one patient with synthetic trials whose figures the tests work out again from the
// same inputs (expectedFigures), without the statistics code under test. Plus a second patient, so
// that rows of another patient would show up.

#include "app/storage/sql_trial_store.h"
#include "app/storage/trial_record_io.h"

#include <QJsonObject>

#include <cmath>

namespace progress_test {

using namespace reachstim;
using namespace reachstim::storage;

inline constexpr const char* kPatient = "P-0007";

// The inputs of one synthetic trial.
struct TrialSpec {
  trials::TrialOutcome outcome = trials::TrialOutcome::Completed;
  double errorCm = 1.0;    // exo error of movement m is (errorCm + m) cm along x
  double trackerCm = 2.0;  // tracker error of movement m is (trackerCm + m) cm along y, invalid for m == 1
  double activeS = 10.0;   // movement m is active for activeS + m seconds
  double chargeUC = 10.0;  // biceps gets chargeUC + k * 0.5 in the k-th sample of a movement
};

inline constexpr int kMovements = 3;
inline constexpr int kSamplesPerMovement = 20;
inline constexpr int kIdleSamples = 10;  // before the first movement, stimulating (must not count)

// The muscle ranges (uC) a session's calibration stores; biceps only is stimulated in the samples.
struct Ranges {
  double threshold = 4.0;
  double max = 24.0;
};

inline QJsonObject calibrationJson(const Ranges& r) {
  QJsonObject stimulation;
  for (Muscle m : kAllMuscles) {
    const double t = m == Muscle::Biceps ? r.threshold : 1.0;
    const double x = m == Muscle::Biceps ? r.max : 30.0;
    stimulation[QString::fromUtf8(name(m).data())] = QJsonObject{{"threshold_uC", t}, {"max_uC", x}};
  }
  return QJsonObject{{"stimulation", stimulation}, {"setup_duration_s", 300.0}};
}

inline trials::TrialRecord makeTrial(const TrialSpec& spec, int number) {
  trials::TrialRecord t;
  t.subject = kPatient;
  t.trial = number;
  t.task = "drinking";
  t.outcome = spec.outcome;
  const char* names[] = {"object", "mouth", "rest"};
  double time = 0.0;
  for (int i = 0; i < kIdleSamples; ++i, time += kSamplePeriod) {
    TelemetryRecord s;
    s.time_s = time;
    s.charge_uC = {50.0, 0, 0, 0};  // outside any movement: excluded
    t.samples.push_back(s);
  }
  for (int m = 0; m < kMovements; ++m) {
    for (int k = 0; k < kSamplesPerMovement; ++k, time += kSamplePeriod) {
      TelemetryRecord s;
      s.time_s = time;
      s.movement = m;
      s.angles = {0.1 * m, 0.2, 0.01 * k};
      s.charge_uC = {k == 0 ? 0.0 : spec.chargeUC + k * 0.5, 0, 0, 0};  // first sample unstimulated
      t.samples.push_back(s);
    }
    trials::MovementResult r;
    r.name = names[m];
    r.active_s = spec.activeS + m;
    r.target_g = {0.3, 0.1 * m, 0.0};
    r.exo_g = r.target_g + Eigen::Vector3d((spec.errorCm + m) / 100.0, 0, 0);
    r.tracker_g = r.target_g + Eigen::Vector3d(0, (spec.trackerCm + m) / 100.0, 0);
    r.tracker_valid = m != 1;
    t.movements.push_back(r);
  }
  return t;
}

struct SessionSpec {
  QDate date;
  std::vector<TrialSpec> trials;
  std::optional<Ranges> ranges;  // nullopt: no calibration stored with the session
};

inline std::vector<SessionSpec> threeSessions() {
  using O = trials::TrialOutcome;
  return {
      {QDate(2026, 3, 2),
       {{O::Completed, 2.0, 3.0, 12.0, 14.0},
        {O::Completed, 1.5, 2.5, 11.0, 12.0},
        {O::Aborted, 9.0, 9.0, 1.0, 40.0}},
       Ranges{4.0, 24.0}},
      {QDate(2026, 3, 9),
       {{O::Completed, 1.0, 2.0, 10.0, 12.0}, {O::Completed, 1.2, 1.8, 9.5, 11.0}},
       Ranges{5.0, 25.0}},
      {QDate(2026, 3, 23),
       {{O::Completed, 0.8, 1.5, 9.0, 10.0}, {O::EmergencyStop, 5.0, 5.0, 2.0, 30.0}},
       std::nullopt},
  };
}

// The value, or the test binary stops with the store's message (set-up must not fail silently).
template <typename T>
T must(Result<T> result) {
  if (!result.ok()) {
    qFatal("test database: %s", result.error().c_str());
  }
  return std::move(result.value());
}

// Builds the database; returns the session ids in order.
inline std::vector<std::int64_t> buildDatabase(const QString& path,
                                               const std::vector<SessionSpec>& sessions) {
  auto store = must(SqlTrialStore::open(path));
  const std::int64_t patient = must(store->addPatient(Patient{0, kPatient, QString(""), {}}));
  const std::int64_t other = must(store->addPatient(Patient{0, "P-0099", QString(""), {}}));
  std::vector<std::int64_t> ids;
  for (const SessionSpec& spec : sessions) {
    const std::int64_t id =
        must(store->addSession(SessionInfo{0, patient, spec.date, "A. Therapist", "spring 3", "5x5 cm"}));
    ids.push_back(id);
    if (spec.ranges) {
      Calibration c;
      c.session_id = id;
      c.kind = "setup";
      c.good = true;
      c.result = calibrationJson(*spec.ranges);
      must(store->addCalibration(c));
      c.good = false;  // a later rejected one with other ranges must be ignored
      c.result = calibrationJson(Ranges{0.0, 100.0});
      must(store->addCalibration(c));
    }
    TrialStart start;
    start.session_id = id;
    int number = 1;
    for (const TrialSpec& t : spec.trials) {
      must(saveTrialRecord(*store, makeTrial(t, number++), start));
    }
  }
  const std::int64_t otherSession =
      must(store->addSession(SessionInfo{0, other, QDate(2026, 3, 5), "B", "", ""}));
  TrialStart start;
  start.session_id = otherSession;
  must(saveTrialRecord(*store, makeTrial(TrialSpec{trials::TrialOutcome::Completed, 30, 30, 30, 30}, 1),
                       start));
  return ids;
}

// A session's figures worked out from the specs alone (the definitions in patient_progress.h).
struct Expected {
  int trials = 0, completed = 0, movements = 0;
  double exoCm = NAN, trackerCm = NAN, taskS = NAN, chargeUC = NAN, levelPercent = NAN, dosePerMovement = NAN;
};

inline Expected expectedFigures(const SessionSpec& spec, const std::optional<Ranges>& ranges) {
  Expected e;
  e.trials = static_cast<int>(spec.trials.size());
  double exo = 0, tracker = 0, task = 0, charge = 0, level = 0;
  int trackerCount = 0, stimulated = 0;
  for (const TrialSpec& t : spec.trials) {
    if (t.outcome != trials::TrialOutcome::Completed) {
      continue;
    }
    ++e.completed;
    for (int m = 0; m < kMovements; ++m) {
      ++e.movements;
      exo += t.errorCm + m;  // along one axis, so the distance is the offset itself
      if (m != 1) {
        tracker += t.trackerCm + m;
        ++trackerCount;
      }
      task += t.activeS + m;
      for (int k = 1; k < kSamplesPerMovement; ++k) {
        const double q = t.chargeUC + k * 0.5;
        charge += q;
        ++stimulated;
        if (ranges) {
          level += (q - ranges->threshold) / (ranges->max - ranges->threshold);
        }
      }
    }
  }
  if (e.completed > 0) {
    e.exoCm = exo / e.movements;
    e.trackerCm = tracker / trackerCount;
    e.taskS = task / e.completed;
    e.chargeUC = charge / stimulated;
    e.levelPercent = ranges ? 100.0 * level / stimulated : NAN;
    e.dosePerMovement = charge * kSamplePeriod / e.movements;
  }
  return e;
}

}  // namespace progress_test
