#pragma once
// What the PDF session report says, as plain sections: patient and session, the calibration summary,
// the trials table and, per trial, its movements table and two plots over the trial time (joint angles
// in deg, pulse charges in uC). Computed here (Qt Core) so that tests check the content and the PDF
// writer only lays it out. Texts go through ReportText::tr (report_text.h).

#include "app/reports/session_export.h"

#include <QPointF>
#include <QString>
#include <QStringList>

#include <vector>

namespace reachstim::reports {

// One curve of a plot; a NaN y leaves a gap.
struct PlotSeries {
  QString name;
  std::vector<QPointF> points;  // x ascending
};

// A line plot the PDF writer draws (axes from the finite data, ticks, legend).
struct ReportPlot {
  QString title;
  QString xLabel;  // with the unit, e.g. "time s"
  QString yLabel;
  std::vector<PlotSeries> series;
  bool markers = false;  // dots at the points (few points, e.g. one per session)
  double height_mm = 0;  // on the page; 0: the writer's default
};

struct ReportSection {
  QString heading;
  QStringList lines;        // "label: value" lines before the table
  QStringList tableHeader;  // empty: no table
  std::vector<QStringList> tableRows;
  std::vector<ReportPlot> plots;  // after the table
};

// At most this many points per curve in a trial plot: longer trials are drawn from every n-th sample.
inline constexpr int kMaxPlotPoints = 500;

// Any thread; not RT-safe. The angle and charge plots of one trial (every n-th sample, see above).
std::vector<ReportPlot> trialPlots(const trials::TrialRecord& record);

// Any thread; not RT-safe. Errors in cm, durations in s, as the paper's Tables 2-4 give them.
std::vector<ReportSection> sessionReportSections(const SessionReport& report);

// Any thread; not RT-safe. "ReachStim session <date>, patient <code>".
QString sessionReportTitle(const SessionReport& report);

}  // namespace reachstim::reports
