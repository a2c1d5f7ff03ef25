#pragma once
// The session report as a PDF (QPdfWriter, A4): the sections of sessionReportSections() laid out as
// headings, lines, tables and plots (report_plot_painter.h, vector curves), with page breaks and page
// numbers. The progress report (progress_report.h) goes through the same writer. Needs a QGuiApplication
// (fonts); the offscreen platform is enough.

#include "app/reports/session_report.h"

namespace reachstim::reports {

// GUI thread (QPainter on a QPdfWriter); not RT-safe. Returns the number of pages written.
Result<int> writeSessionPdf(const QString& title, const std::vector<ReportSection>& sections,
                            const QString& path);

// GUI thread; not RT-safe. The report of `report` (see sessionReportSections) into `path`.
Result<int> writeSessionPdf(const SessionReport& report, const QString& path);

}  // namespace reachstim::reports
