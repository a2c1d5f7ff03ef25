#include "app/storage/trial_rows.h"

#include "app/storage/sql_helpers.h"

#include <algorithm>
#include <cstring>

namespace reachstim::storage {

// Charges in channel order (MuscleArray): biceps, anterior, posterior, medial.
const char* const kInsertSampleSql =
    "INSERT INTO samples (trial_id, seq, time_s, theta_u, phi_u, theta_f, ref_theta_u, ref_phi_u, "
    "ref_theta_f, q_biceps, q_deltoid_ant, q_deltoid_post, q_deltoid_med, brake_theta_u, brake_phi_u, "
    "brake_theta_f, tracker_x_k, tracker_y_k, tracker_z_k, tracker_valid, movement, active_joint, phase) "
    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";
const char* const kSelectSamplesSql =
    "SELECT time_s, theta_u, phi_u, theta_f, ref_theta_u, ref_phi_u, ref_theta_f, q_biceps, q_deltoid_ant, "
    "q_deltoid_post, q_deltoid_med, brake_theta_u, brake_phi_u, brake_theta_f, tracker_x_k, tracker_y_k, "
    "tracker_z_k, tracker_valid, movement, active_joint, phase FROM samples WHERE trial_id = ? ORDER BY seq";
const char* const kInsertEventSql =
    "INSERT INTO events (trial_id, seq, time_s, kind, detail) VALUES (?, ?, ?, ?, ?)";
const char* const kSelectEventsSql =
    "SELECT time_s, kind, detail FROM events WHERE trial_id = ? ORDER BY time_s, seq";
const char* const kInsertMovementSql =
    "INSERT INTO movements (trial_id, ordinal, name, start_s, end_s, active_s, target_x, target_y, "
    "target_z, exo_x, exo_y, exo_z, tracker_x, tracker_y, tracker_z, tracker_valid, slips, corrections, "
    "outcome) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";
const char* const kSelectMovementsSql =
    "SELECT name, start_s, end_s, active_s, target_x, target_y, target_z, exo_x, exo_y, exo_z, tracker_x, "
    "tracker_y, tracker_z, tracker_valid, slips, corrections, outcome FROM movements WHERE trial_id = ? "
    "ORDER BY ordinal";

void bindSample(QSqlQuery& query, std::int64_t trialId, std::int64_t seq, const TelemetryRecord& s) {
  query.addBindValue(QVariant::fromValue(trialId));
  query.addBindValue(QVariant::fromValue(seq));
  query.addBindValue(s.time_s);
  for (double a : s.angles) {
    query.addBindValue(nullableReal(a));
  }
  for (double r : s.reference) {
    query.addBindValue(nullableReal(r));
  }
  for (double q : s.charge_uC) {
    query.addBindValue(nullableReal(q));
  }
  for (bool locked : s.brakes_locked) {
    query.addBindValue(locked ? 1 : 0);
  }
  for (double v : s.tracker_k) {
    query.addBindValue(nullableReal(v));
  }
  query.addBindValue(s.tracker_valid ? 1 : 0);
  query.addBindValue(s.movement);
  query.addBindValue(s.active_joint);
  query.addBindValue(s.phase);
}

TelemetryRecord readSample(const QSqlQuery& query) {
  TelemetryRecord s;
  int c = 0;
  s.time_s = query.value(c++).toDouble();
  for (double& a : s.angles) {
    a = realOrNaN(query.value(c++));
  }
  for (double& r : s.reference) {
    r = realOrNaN(query.value(c++));
  }
  for (double& q : s.charge_uC) {
    q = realOrNaN(query.value(c++));
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s.brakes_locked[j] = query.value(c++).toInt() != 0;
  }
  for (double& v : s.tracker_k) {
    v = realOrNaN(query.value(c++));
  }
  s.tracker_valid = query.value(c++).toInt() != 0;
  s.movement = query.value(c++).toInt();
  s.active_joint = query.value(c++).toInt();
  s.phase = query.value(c++).toInt();
  return s;
}

void bindEvent(QSqlQuery& query, std::int64_t trialId, std::int64_t seq, const Event& e) {
  query.addBindValue(QVariant::fromValue(trialId));
  query.addBindValue(QVariant::fromValue(seq));
  query.addBindValue(e.time_s);
  query.addBindValue(QString::fromUtf8(name(e.kind)));
  const std::size_t length = strnlen(e.detail.data(), e.detail.size());
  query.addBindValue(QString::fromUtf8(e.detail.data(), static_cast<qsizetype>(length)));
}

Result<Event> readEvent(const QSqlQuery& query) {
  Event e;
  e.time_s = query.value(0).toDouble();
  const QString kindText = query.value(1).toString();
  const auto kind = eventKindFromText(kindText);
  if (!kind) {
    return Error{"unknown event kind '" + kindText.toStdString() + "'"};
  }
  e.kind = *kind;
  const QByteArray detail = query.value(2).toString().toUtf8();
  std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(detail.size()), e.detail.size() - 1);
  // A long text is cut at a character boundary: half a UTF-8 sequence would be invalid text in the exports
  // (fuzz_db_rows' UTF-8 property on the corpus input long_detail).
  while (n > 0 && n < static_cast<std::size_t>(detail.size()) &&
         (static_cast<unsigned char>(detail[static_cast<qsizetype>(n)]) & 0xC0) == 0x80) {
    --n;
  }
  std::memcpy(e.detail.data(), detail.constData(), n);
  return e;
}

void bindMovement(QSqlQuery& query, std::int64_t trialId, int ordinal, const trials::MovementResult& m) {
  query.addBindValue(QVariant::fromValue(trialId));
  query.addBindValue(ordinal);
  query.addBindValue(QString::fromStdString(m.name));
  query.addBindValue(nullableReal(m.start_s));
  query.addBindValue(nullableReal(m.end_s));
  query.addBindValue(nullableReal(m.active_s));
  for (const Eigen::Vector3d* p : {&m.target_g, &m.exo_g, &m.tracker_g}) {
    for (int i = 0; i < 3; ++i) {
      query.addBindValue(nullableReal((*p)[i]));
    }
  }
  query.addBindValue(m.tracker_valid ? 1 : 0);
  query.addBindValue(m.slips);
  query.addBindValue(m.corrections);
  query.addBindValue(QString::fromUtf8(trials::name(m.outcome)));
}

Result<trials::MovementResult> readMovement(const QSqlQuery& query) {
  trials::MovementResult m;
  int c = 0;
  m.name = query.value(c++).toString().toStdString();
  m.start_s = realOrNaN(query.value(c++));
  m.end_s = realOrNaN(query.value(c++));
  m.active_s = realOrNaN(query.value(c++));
  for (Eigen::Vector3d* p : {&m.target_g, &m.exo_g, &m.tracker_g}) {
    for (int i = 0; i < 3; ++i) {
      (*p)[i] = realOrNaN(query.value(c++));
    }
  }
  m.tracker_valid = query.value(c++).toInt() != 0;
  m.slips = query.value(c++).toInt();
  m.corrections = query.value(c++).toInt();
  const QString outcomeText = query.value(c++).toString();
  const auto outcome = movementOutcomeFromText(outcomeText);
  if (!outcome) {
    return Error{"unknown movement outcome '" + outcomeText.toStdString() + "'"};
  }
  m.outcome = *outcome;
  return m;
}

std::optional<trials::TrialOutcome> trialOutcomeFromText(const QString& text) {
  using trials::TrialOutcome;
  for (TrialOutcome o : {TrialOutcome::Completed, TrialOutcome::Aborted, TrialOutcome::EmergencyStop,
                         TrialOutcome::Interrupted}) {
    if (text == QLatin1String(trials::name(o))) {
      return o;
    }
  }
  return std::nullopt;
}

std::optional<motion::MovementOutcome> movementOutcomeFromText(const QString& text) {
  using motion::MovementOutcome;
  for (MovementOutcome o :
       {MovementOutcome::Reached, MovementOutcome::Saturated, MovementOutcome::TimedOut,
        MovementOutcome::OffTarget, MovementOutcome::Unreachable, MovementOutcome::Aborted}) {
    if (text == QLatin1String(trials::name(o))) {
      return o;
    }
  }
  return std::nullopt;
}

std::optional<EventKind> eventKindFromText(const QString& text) {
  for (EventKind k :
       {EventKind::Info, EventKind::PhaseChange, EventKind::Confirmation, EventKind::BrakeSlip,
        EventKind::SafetyFault, EventKind::EmergencyStop, EventKind::Overrun, EventKind::FatigueWarning}) {
    if (text == QLatin1String(name(k))) {
      return k;
    }
  }
  return std::nullopt;
}

}  // namespace reachstim::storage
