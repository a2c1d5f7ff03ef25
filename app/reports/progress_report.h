#pragma once
// The progress of one patient over sessions (patient_progress.h) as files: progress.csv and the
// sections of progress.pdf (a sessions table and three plots across sessions: positioning error,
// task time, stimulation needed), which writeSessionPdf() lays out. Qt Core.

#include "app/reports/patient_progress.h"
#include "app/reports/session_report.h"

namespace reachstim::reports {

// progress.csv's header, in column order; units in the names (cm, s, uC, percent, uC*s).
QStringList progressCsvHeader();
// Any thread; not RT-safe. One row per session; empty fields for NaN. '.' decimals (RFC 4180, csv_writer).
QStringList progressCsvRow(const SessionProgress& row);
// Any thread; not RT-safe. Writes header and rows to `path`.
storage::Status writeProgressCsv(const QString& path, const std::vector<SessionProgress>& rows);

// Any thread; not RT-safe. "ReachStim progress, patient <code>".
QString progressReportTitle(const QString& patientCode);
// Any thread; not RT-safe. The plots' x axis is days since the first session.
std::vector<ReportSection> progressReportSections(const QString& patientCode,
                                                  const std::vector<SessionProgress>& rows);

}  // namespace reachstim::reports
