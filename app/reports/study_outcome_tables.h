#pragma once
// The two tables of tables.md / tables.csv beyond the paper's (issue 14): the task success per subject
// and overall (engine/trials/trial_success.h), and how the joints arrive at their brakes, the speed at
// lock and the slide after lock per joint (engine/trials/lock_metrics.h). "all" pools the trials (or the
// locks) of every subject that ran; it is not a mean of the subjects' figures. Used by study_tables.cpp.

#include "app/reports/csv_writer.h"
#include "app/reports/study_tables.h"

#include <QTextStream>

#include <vector>

namespace reachstim::reports {

void writeOutcomeTablesMarkdown(QTextStream& out, const std::vector<SubjectStudy>& subjects);

// Rows
// `success,<subject>,trials|trials_succeeded|task_success_fraction|movements|movements_within_3cm,<value>,`
// and
// `lock,<subject>,<joint>_locks|<joint>_speed_at_lock_{median,p95}_deg_s|<joint>_slide_after_lock_{median,p95}_deg,<value>,`.
void writeOutcomeTablesCsv(CsvWriter& csv, const std::vector<SubjectStudy>& subjects);

}  // namespace reachstim::reports
