#pragma once
// TrialRecord <-> database rows: one sample row per TelemetryRecord (every field), one event row per
// Event, one movement row per MovementResult, and the enum names the rows use. The SQL text lives here
// next to the bind/read code so the column order is written down once.

#include "app/storage/storage_types.h"

#include <QSqlQuery>

#include <optional>

namespace reachstim::storage {

extern const char* const kInsertSampleSql;     // (trial_id, seq, ...fields)
extern const char* const kSelectSamplesSql;    // WHERE trial_id = ? ORDER BY seq
extern const char* const kInsertEventSql;      // (trial_id, seq, time_s, kind, detail)
extern const char* const kSelectEventsSql;     // WHERE trial_id = ? ORDER BY seq
extern const char* const kInsertMovementSql;   // (trial_id, ordinal, ...fields)
extern const char* const kSelectMovementsSql;  // WHERE trial_id = ? ORDER BY ordinal

// Any thread that owns the query; not RT-safe. Bind all values of one row (positional, in SQL order).
void bindSample(QSqlQuery& query, std::int64_t trialId, std::int64_t seq, const TelemetryRecord& sample);
void bindEvent(QSqlQuery& query, std::int64_t trialId, std::int64_t seq, const Event& event);
void bindMovement(QSqlQuery& query, std::int64_t trialId, int ordinal, const trials::MovementResult& m);

// Any thread that owns the query; not RT-safe. Read the current row of the matching SELECT; an error
// names the unknown enum text of a damaged or foreign row.
TelemetryRecord readSample(const QSqlQuery& query);
Result<Event> readEvent(const QSqlQuery& query);
Result<trials::MovementResult> readMovement(const QSqlQuery& query);

// Any thread; not RT-safe. The inverse of the name() functions of the engine's enums.
std::optional<trials::TrialOutcome> trialOutcomeFromText(const QString& text);
std::optional<motion::MovementOutcome> movementOutcomeFromText(const QString& text);
std::optional<EventKind> eventKindFromText(const QString& text);

}  // namespace reachstim::storage
