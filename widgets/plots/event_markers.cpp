#include "widgets/plots/event_markers.h"

#include <qcustomplot.h>

#include <algorithm>

namespace reachstim::plots {

namespace {

QColor colour(EventKind kind) {
  switch (kind) {
    case EventKind::BrakeSlip:
    case EventKind::FatigueWarning:
      return QColor(230, 120, 0);
    case EventKind::SafetyFault:
    case EventKind::EmergencyStop:
    case EventKind::Overrun:
      return QColor(200, 0, 0);
    case EventKind::Confirmation:
      return QColor(0, 140, 60);
    case EventKind::PhaseChange:
    case EventKind::Info:
      break;
  }
  return QColor(110, 110, 110);
}

}  // namespace

EventMarkers::EventMarkers(QCustomPlot* plot, QList<QCPAxisRect*> rects) : plot_(plot), rects_(rects) {}

QString EventMarkers::label(EventKind kind) {
  switch (kind) {
    case EventKind::Info:
      return tr("info");
    case EventKind::PhaseChange:
      return tr("phase");
    case EventKind::Confirmation:
      return tr("answer");
    case EventKind::BrakeSlip:
      return tr("slip");
    case EventKind::SafetyFault:
      return tr("fault");
    case EventKind::EmergencyStop:
      return tr("E-STOP");
    case EventKind::Overrun:
      return tr("overrun");
    case EventKind::FatigueWarning:
      return tr("fatigue");
  }
  return {};
}

void EventMarkers::add(const Event& event) {
  if (count() >= kMaxMarkers) {
    removeFront();
  }
  QPen pen(colour(event.kind), 0, Qt::DashLine);
  Marker marker{event.time_s, {}};
  for (QCPAxisRect* rect : rects_) {
    auto* line = new QCPItemStraightLine(plot_);
    line->setClipAxisRect(rect);
    line->setPen(pen);
    for (QCPItemPosition* p : {line->point1, line->point2}) {
      p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    }
    line->point1->setCoords(event.time_s, 0.0);
    line->point2->setCoords(event.time_s, 1.0);
    marker.items.push_back(line);
  }
  if (!rects_.isEmpty()) {
    QCPAxisRect* top = rects_.front();
    auto* text = new QCPItemText(plot_);
    text->setClipAxisRect(top);
    text->position->setAxes(top->axis(QCPAxis::atBottom), top->axis(QCPAxis::atLeft));
    text->position->setAxisRect(top);
    text->position->setTypeX(QCPItemPosition::ptPlotCoords);
    text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    text->setText(label(event.kind));
    text->setColor(colour(event.kind));
    text->setPadding(QMargins(2, 1, 2, 1));
    marker.row = labelRow(event.time_s);
    marker.label_end_s = event.time_s + labelSeconds(top, *text);
    const QFontMetrics metrics(text->font());
    const double rowRatio = top->height() > 0 ? (metrics.height() + 2.0) / top->height() : 0.0;
    text->position->setCoords(event.time_s, marker.row * rowRatio);
    marker.items.push_back(text);
  }
  markers_.push_back(std::move(marker));
}

double EventMarkers::labelSeconds(const QCPAxisRect* rect, const QCPItemText& text) {
  const QCPRange range = rect->axis(QCPAxis::atBottom)->range();
  if (rect->width() <= 0) {
    return 0.0;  // not laid out yet: nothing to stagger against
  }
  const int px = QFontMetrics(text.font()).horizontalAdvance(text.text()) + 4;  // the padding
  return px * range.size() / rect->width();
}

int EventMarkers::labelRow(double time_s) const {
  // Events a moment apart (a phase change, then a slip) would print their labels over each other: each
  // label takes the first row, from the top, that no label still running at its time holds.
  for (int row = 0; row < kLabelRows; ++row) {
    const bool taken = std::any_of(markers_.begin(), markers_.end(),
                                   [&](const Marker& m) { return m.row == row && m.label_end_s > time_s; });
    if (!taken) {
      return row;
    }
  }
  return kLabelRows - 1;  // a burst: the last row overlaps rather than covering the plot
}

void EventMarkers::removeFront() {
  for (QCPAbstractItem* item : markers_.front().items) {
    plot_->removeItem(item);
  }
  markers_.pop_front();
}

void EventMarkers::removeBefore(double time_s) {
  while (!markers_.empty() && markers_.front().time_s < time_s) {
    removeFront();
  }
}

void EventMarkers::clear() {
  while (!markers_.empty()) {
    removeFront();
  }
}

}  // namespace reachstim::plots
