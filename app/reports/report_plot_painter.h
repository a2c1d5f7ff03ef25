#pragma once
// Draws one ReportPlot (session_report.h) with QPainter into a rectangle: frame, axes with round tick
// values from the finite data, the curves as polylines (a NaN y breaks the line), title and legend.
// Vector output, so it is sharp in a PDF at any zoom. Qt Gui (QPainter); no Widgets.

#include "app/reports/session_report.h"

#include <QRect>

class QPainter;

namespace reachstim::reports {

// The thread that owns the painter (GUI thread for a QPdfWriter); not RT-safe. `textPoints` is the font
// size of the ticks and legend; the title is drawn one point larger and bold.
void paintReportPlot(QPainter& painter, const QRect& area, const ReportPlot& plot, int textPoints);

// Any thread. Round tick values covering [low, high] (about `count` of them, 1-2-5 steps).
std::vector<double> niceTicks(double low, double high, int count);

}  // namespace reachstim::reports
